<?xml version="1.0" encoding="UTF-8"?>
<CASE ID="close-bedroom-door-at-night">
  <DESCRIPTION>Shut the bedroom door</DESCRIPTION>
  <CTASKCATEGORY>ClosingDoor</CTASKCATEGORY>
  <CHANDLINGOBJECT>door</CHANDLINGOBJECT>
  <COBJECTSTATE>open</COBJECTSTATE>
  <CONTAINER/>
  <CONTEXTINFORMATION>
    <FEATURE NAME="Location" TYPE="string">living_room</FEATURE>
    <FEATURE NAME="Identity" TYPE="string">grandmother</FEATURE>
    <FEATURE NAME="Time" TYPE="time">01:00</FEATURE>
    <FEATURE NAME="Target" TYPE="string">bedroom</FEATURE>
    <FEATURE NAME="Noise" TYPE="string">calm</FEATURE>
  </CONTEXTINFORMATION>
  <PROVENANCE SOURCE="hand-written"/>
  <NUMST>3</NUMST>
  <SUBTASK ID="1" NAME="Find_object">
    <STARGET>door:bedroom</STARGET>
    <SHOBJECT/>
    <NUMAT>1</NUMAT>
    <ATOMICACTION ID="1" NAME="FindLocationFromKB" VALUE="door:bedroom"/>
  </SUBTASK>
  <SUBTASK ID="2" NAME="Move_to_location">
    <STARGET>door:bedroom</STARGET>
    <SHOBJECT/>
    <NUMAT>2</NUMAT>
    <ATOMICACTION ID="1" NAME="InvokePathPlanner" VALUE="door:bedroom"/>
    <ATOMICACTION ID="2" NAME="Navigation" VALUE="door:bedroom">
      <ONFAILURE TARGET="2.1" RETRIES="2"/>
    </ATOMICACTION>
  </SUBTASK>
  <SUBTASK ID="3" NAME="Open_door">
    <STARGET>door:bedroom</STARGET>
    <SHOBJECT>door</SHOBJECT>
    <NUMAT>5</NUMAT>
    <ATOMICACTION ID="1" NAME="CheckDoorState" VALUE=""/>
    <ATOMICACTION ID="2" NAME="InvokeArmMotionPlanner" VALUE="door:bedroom"/>
    <ATOMICACTION ID="3" NAME="SwingDoor" VALUE="close">
      <ONFAILURE TARGET="3.2" RETRIES="2"/>
    </ATOMICACTION>
    <ATOMICACTION ID="4" NAME="CheckDoorState" VALUE=""/>
    <ATOMICACTION ID="5" NAME="StowArm" VALUE=""/>
  </SUBTASK>
</CASE>
