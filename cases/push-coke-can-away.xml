<?xml version="1.0" encoding="UTF-8"?>
<CASE ID="push-coke-can-away">
  <DESCRIPTION>Push the can away</DESCRIPTION>
  <CTASKCATEGORY>Pushing</CTASKCATEGORY>
  <CHANDLINGOBJECT>coke</CHANDLINGOBJECT>
  <COBJECTSTATE>can</COBJECTSTATE>
  <CONTAINER/>
  <CONTEXTINFORMATION>
    <FEATURE NAME="Location" TYPE="string">kitchen</FEATURE>
    <FEATURE NAME="Identity" TYPE="string">daughter</FEATURE>
    <FEATURE NAME="Time" TYPE="time">17:00</FEATURE>
    <FEATURE NAME="Target" TYPE="string">kitchen</FEATURE>
    <FEATURE NAME="Noise" TYPE="string">noisy</FEATURE>
  </CONTEXTINFORMATION>
  <PROVENANCE SOURCE="hand-written"/>
  <NUMST>3</NUMST>
  <SUBTASK ID="1" NAME="Find_object">
    <STARGET>kitchen</STARGET>
    <SHOBJECT>coke</SHOBJECT>
    <NUMAT>2</NUMAT>
    <ATOMICACTION ID="1" NAME="FindLocationFromKB" VALUE="coke"/>
    <ATOMICACTION ID="2" NAME="FindLocationFromVision" VALUE="far-field"/>
  </SUBTASK>
  <SUBTASK ID="2" NAME="Move_to_location">
    <STARGET>coke</STARGET>
    <SHOBJECT/>
    <NUMAT>3</NUMAT>
    <ATOMICACTION ID="1" NAME="InvokePathPlanner" VALUE="coke"/>
    <ATOMICACTION ID="2" NAME="Navigation" VALUE="coke"/>
    <ATOMICACTION ID="3" NAME="FindLocationFromVision" VALUE="near-field">
      <ONFAILURE TARGET="2.1" RETRIES="2"/>
    </ATOMICACTION>
  </SUBTASK>
  <SUBTASK ID="3" NAME="Push_object">
    <STARGET/>
    <SHOBJECT>coke</SHOBJECT>
    <NUMAT>5</NUMAT>
    <ATOMICACTION ID="1" NAME="InvokeArmMotionPlanner" VALUE="coke"/>
    <ATOMICACTION ID="2" NAME="MoveArm" VALUE="coke"/>
    <ATOMICACTION ID="3" NAME="PushWithArm" VALUE="0.2">
      <ONFAILURE TARGET="3.1" RETRIES="2"/>
    </ATOMICACTION>
    <ATOMICACTION ID="4" NAME="CheckStability" VALUE=""/>
    <ATOMICACTION ID="5" NAME="StowArm" VALUE=""/>
  </SUBTASK>
</CASE>
