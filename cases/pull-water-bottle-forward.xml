<?xml version="1.0" encoding="UTF-8"?>
<CASE ID="pull-water-bottle-forward">
  <DESCRIPTION>Pull the bottle forward</DESCRIPTION>
  <CTASKCATEGORY>Pulling</CTASKCATEGORY>
  <CHANDLINGOBJECT>water</CHANDLINGOBJECT>
  <COBJECTSTATE>bottle</COBJECTSTATE>
  <CONTAINER/>
  <CONTEXTINFORMATION>
    <FEATURE NAME="Location" TYPE="string">kitchen</FEATURE>
    <FEATURE NAME="Identity" TYPE="string">son</FEATURE>
    <FEATURE NAME="Time" TYPE="time">19:00</FEATURE>
    <FEATURE NAME="Target" TYPE="string">kitchen</FEATURE>
    <FEATURE NAME="Noise" TYPE="string">noisy</FEATURE>
  </CONTEXTINFORMATION>
  <PROVENANCE SOURCE="hand-written"/>
  <NUMST>4</NUMST>
  <SUBTASK ID="1" NAME="Find_object">
    <STARGET>kitchen</STARGET>
    <SHOBJECT>water</SHOBJECT>
    <NUMAT>2</NUMAT>
    <ATOMICACTION ID="1" NAME="FindLocationFromKB" VALUE="water"/>
    <ATOMICACTION ID="2" NAME="FindLocationFromVision" VALUE="far-field"/>
  </SUBTASK>
  <SUBTASK ID="2" NAME="Move_to_location">
    <STARGET>water</STARGET>
    <SHOBJECT/>
    <NUMAT>3</NUMAT>
    <ATOMICACTION ID="1" NAME="InvokePathPlanner" VALUE="water"/>
    <ATOMICACTION ID="2" NAME="Navigation" VALUE="water"/>
    <ATOMICACTION ID="3" NAME="FindLocationFromVision" VALUE="near-field">
      <ONFAILURE TARGET="2.1" RETRIES="2"/>
    </ATOMICACTION>
  </SUBTASK>
  <SUBTASK ID="3" NAME="Grasp_object">
    <STARGET/>
    <SHOBJECT>water</SHOBJECT>
    <NUMAT>6</NUMAT>
    <ATOMICACTION ID="1" NAME="CalculateGraspType" VALUE="cylinder"/>
    <ATOMICACTION ID="2" NAME="InvokeArmMotionPlanner" VALUE="water"/>
    <ATOMICACTION ID="3" NAME="MoveArm" VALUE="water"/>
    <ATOMICACTION ID="4" NAME="PreshapeGripper" VALUE="cylinder">
      <ONFAILURE TARGET="3.2" RETRIES="2"/>
    </ATOMICACTION>
    <ATOMICACTION ID="5" NAME="GraspCylinder" VALUE="water"/>
    <ATOMICACTION ID="6" NAME="StowArm" VALUE=""/>
  </SUBTASK>
  <SUBTASK ID="4" NAME="Pull_object">
    <STARGET/>
    <SHOBJECT>water</SHOBJECT>
    <NUMAT>4</NUMAT>
    <ATOMICACTION ID="1" NAME="PullWithArm" VALUE="0.1"/>
    <ATOMICACTION ID="2" NAME="Release" VALUE=""/>
    <ATOMICACTION ID="3" NAME="CheckStability" VALUE=""/>
    <ATOMICACTION ID="4" NAME="StowArm" VALUE=""/>
  </SUBTASK>
</CASE>
