<?xml version="1.0" encoding="UTF-8"?>
<CASE ID="put-water-bottle-away">
  <DESCRIPTION>Put the water bottle away on the shelf</DESCRIPTION>
  <CTASKCATEGORY>PuttingAway</CTASKCATEGORY>
  <CHANDLINGOBJECT>water</CHANDLINGOBJECT>
  <COBJECTSTATE>bottle</COBJECTSTATE>
  <CONTAINER/>
  <CONTEXTINFORMATION>
    <FEATURE NAME="Location" TYPE="string">bedroom</FEATURE>
    <FEATURE NAME="Identity" TYPE="string">son</FEATURE>
    <FEATURE NAME="Time" TYPE="time">23:30</FEATURE>
    <FEATURE NAME="Target" TYPE="string">bedroom</FEATURE>
    <FEATURE NAME="Noise" TYPE="string">calm</FEATURE>
  </CONTEXTINFORMATION>
  <PROVENANCE SOURCE="hand-written"/>
  <NUMST>6</NUMST>
  <SUBTASK ID="1" NAME="Find_object">
    <STARGET>bedroom</STARGET>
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
    <SHOBJECT>water</SHOBJECT>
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
