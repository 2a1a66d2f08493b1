<?xml version="1.0" encoding="UTF-8"?>
<CASE ID="pull-cup-closer">
  <DESCRIPTION>Pull the cup toward you</DESCRIPTION>
  <CTASKCATEGORY>Pulling</CTASKCATEGORY>
  <CHANDLINGOBJECT>cup</CHANDLINGOBJECT>
  <COBJECTSTATE>cup</COBJECTSTATE>
  <CONTAINER/>
  <CONTEXTINFORMATION>
    <FEATURE NAME="Location" TYPE="string">kitchen</FEATURE>
    <FEATURE NAME="Identity" TYPE="string">father</FEATURE>
    <FEATURE NAME="Time" TYPE="time">08:30</FEATURE>
    <FEATURE NAME="Target" TYPE="string">kitchen</FEATURE>
    <FEATURE NAME="Noise" TYPE="string">normal</FEATURE>
  </CONTEXTINFORMATION>
  <PROVENANCE SOURCE="hand-written"/>
  <NUMST>4</NUMST>
  <SUBTASK ID="1" NAME="Find_object">
    <STARGET>kitchen</STARGET>
    <SHOBJECT>cup</SHOBJECT>
    <NUMAT>2</NUMAT>
    <ATOMICACTION ID="1" NAME="FindLocationFromKB" VALUE="cup"/>
    <ATOMICACTION ID="2" NAME="FindLocationFromVision" VALUE="far-field"/>
  </SUBTASK>
  <SUBTASK ID="2" NAME="Move_to_location">
    <STARGET>cup</STARGET>
    <SHOBJECT/>
    <NUMAT>3</NUMAT>
    <ATOMICACTION ID="1" NAME="InvokePathPlanner" VALUE="cup"/>
    <ATOMICACTION ID="2" NAME="Navigation" VALUE="cup"/>
    <ATOMICACTION ID="3" NAME="FindLocationFromVision" VALUE="near-field">
      <ONFAILURE TARGET="2.1" RETRIES="2"/>
    </ATOMICACTION>
  </SUBTASK>
  <SUBTASK ID="3" NAME="Grasp_object">
    <STARGET/>
    <SHOBJECT>cup</SHOBJECT>
    <NUMAT>6</NUMAT>
    <ATOMICACTION ID="1" NAME="CalculateGraspType" VALUE="cylinder"/>
    <ATOMICACTION ID="2" NAME="InvokeArmMotionPlanner" VALUE="cup"/>
    <ATOMICACTION ID="3" NAME="MoveArm" VALUE="cup"/>
    <ATOMICACTION ID="4" NAME="PreshapeGripper" VALUE="cylinder">
      <ONFAILURE TARGET="3.2" RETRIES="2"/>
    </ATOMICACTION>
    <ATOMICACTION ID="5" NAME="GraspCylinder" VALUE="cup"/>
    <ATOMICACTION ID="6" NAME="StowArm" VALUE=""/>
  </SUBTASK>
  <SUBTASK ID="4" NAME="Pull_object">
    <STARGET/>
    <SHOBJECT>cup</SHOBJECT>
    <NUMAT>4</NUMAT>
    <ATOMICACTION ID="1" NAME="PullWithArm" VALUE="0.15"/>
    <ATOMICACTION ID="2" NAME="Release" VALUE=""/>
    <ATOMICACTION ID="3" NAME="CheckStability" VALUE=""/>
    <ATOMICACTION ID="4" NAME="StowArm" VALUE=""/>
  </SUBTASK>
</CASE>
