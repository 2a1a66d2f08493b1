<?xml version="1.0" encoding="UTF-8"?>
<CASE ID="open-kitchen-door-for-guest">
  <DESCRIPTION>Could you open the kitchen door</DESCRIPTION>
  <CTASKCATEGORY>OpeningDoor</CTASKCATEGORY>
  <CHANDLINGOBJECT>door</CHANDLINGOBJECT>
  <COBJECTSTATE>closed</COBJECTSTATE>
  <CONTAINER/>
  <CONTEXTINFORMATION>
    <FEATURE NAME="Location" TYPE="string">living_room</FEATURE>
    <FEATURE NAME="Identity" TYPE="string">guest</FEATURE>
    <FEATURE NAME="Time" TYPE="time">18:00</FEATURE>
    <FEATURE NAME="Target" TYPE="string">kitchen</FEATURE>
    <FEATURE NAME="Noise" TYPE="string">noisy</FEATURE>
  </CONTEXTINFORMATION>
  <PROVENANCE SOURCE="hand-written"/>
  <NUMST>3</NUMST>
  <SUBTASK ID="1" NAME="Find_object">
    <STARGET>door:kitchen</STARGET>
    <SHOBJECT/>
    <NUMAT>1</NUMAT>
    <ATOMICACTION ID="1" NAME="FindLocationFromKB" VALUE="door:kitchen"/>
  </SUBTASK>
  <SUBTASK ID="2" NAME="Move_to_location">
    <STARGET>door:kitchen</STARGET>
    <SHOBJECT/>
    <NUMAT>2</NUMAT>
    <ATOMICACTION ID="1" NAME="InvokePathPlanner" VALUE="door:kitchen"/>
    <ATOMICACTION ID="2" NAME="Navigation" VALUE="door:kitchen">
      <ONFAILURE TARGET="2.1" RETRIES="2"/>
    </ATOMICACTION>
  </SUBTASK>
  <SUBTASK ID="3" NAME="Open_door">
    <STARGET>door:kitchen</STARGET>
    <SHOBJECT>door</SHOBJECT>
    <NUMAT>5</NUMAT>
    <ATOMICACTION ID="1" NAME="CheckDoorState" VALUE=""/>
    <ATOMICACTION ID="2" NAME="InvokeArmMotionPlanner" VALUE="door:kitchen"/>
    <ATOMICACTION ID="3" NAME="SwingDoor" VALUE="open">
      <ONFAILURE TARGET="3.2" RETRIES="2"/>
    </ATOMICACTION>
    <ATOMICACTION ID="4" NAME="CheckDoorState" VALUE=""/>
    <ATOMICACTION ID="5" NAME="StowArm" VALUE=""/>
  </SUBTASK>
</CASE>
