<?xml version="1.0" encoding="UTF-8"?>
<CASE ID="put-cup-away">
  <DESCRIPTION>Put the cup away on the shelf</DESCRIPTION>
  <CTASKCATEGORY>PuttingAway</CTASKCATEGORY>
  <CHANDLINGOBJECT>cup</CHANDLINGOBJECT>
  <COBJECTSTATE>cup</COBJECTSTATE>
  <CONTAINER/>
  <CONTEXTINFORMATION>
    <FEATURE NAME="Location" TYPE="string">living_room</FEATURE>
    <FEATURE NAME="Identity" TYPE="string">grandmother</FEATURE>
    <FEATURE NAME="Time" TYPE="time">13:30</FEATURE>
    <FEATURE NAME="Target" TYPE="string">kitchen</FEATURE>
    <FEATURE NAME="Noise" TYPE="string">normal</FEATURE>
  </CONTEXTINFORMATION>
  <PROVENANCE SOURCE="hand-written"/>
  <NUMST>6</NUMST>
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
  <SUBTASK ID="4" NAME="Find_object">
    <STARGET>shelf</STARGET>
    <SHOBJECT/>
    <NUMAT>1</NUMAT>
    <ATOMICACTION ID="1" NAME="FindLocationFromKB" VALUE="shelf"/>
  </SUBTASK>
  <SUBTASK ID="5" NAME="Move_to_location">
    <STARGET>shelf</STARGET>
    <SHOBJECT/>
    <NUMAT>2</NUMAT>
    <ATOMICACTION ID="1" NAME="InvokePathPlanner" VALUE="shelf"/>
    <ATOMICACTION ID="2" NAME="Navigation" VALUE="shelf">
      <ONFAILURE TARGET="5.1" RETRIES="2"/>
    </ATOMICACTION>
  </SUBTASK>
  <SUBTASK ID="6" NAME="Place_object">
    <STARGET>shelf</STARGET>
    <SHOBJECT>cup</SHOBJECT>
    <NUMAT>5</NUMAT>
    <ATOMICACTION ID="1" NAME="InvokeArmMotionPlanner" VALUE="shelf"/>
    <ATOMICACTION ID="2" NAME="MoveArm" VALUE="shelf"/>
    <ATOMICACTION ID="3" NAME="Release" VALUE="shelf"/>
    <ATOMICACTION ID="4" NAME="CheckStability" VALUE="">
      <ONFAILURE TARGET="6.1" RETRIES="1"/>
    </ATOMICACTION>
    <ATOMICACTION ID="5" NAME="StowArm" VALUE=""/>
  </SUBTASK>
</CASE>
