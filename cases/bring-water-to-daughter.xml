<?xml version="1.0" encoding="UTF-8"?>
<CASE ID="bring-water-to-daughter">
  <DESCRIPTION>Bring the daughter some water</DESCRIPTION>
  <CTASKCATEGORY>Carrying</CTASKCATEGORY>
  <CHANDLINGOBJECT>water</CHANDLINGOBJECT>
  <COBJECTSTATE>bottle</COBJECTSTATE>
  <CONTAINER>bottle</CONTAINER>
  <CONTEXTINFORMATION>
    <FEATURE NAME="Location" TYPE="string">living_room</FEATURE>
    <FEATURE NAME="Identity" TYPE="string">daughter</FEATURE>
    <FEATURE NAME="Time" TYPE="time">16:00</FEATURE>
    <FEATURE NAME="Target" TYPE="string">kitchen</FEATURE>
    <FEATURE NAME="Noise" TYPE="string">noisy</FEATURE>
  </CONTEXTINFORMATION>
  <PROVENANCE SOURCE="hand-written"/>
  <NUMST>6</NUMST>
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
  <SUBTASK ID="4" NAME="Find_object">
    <STARGET>user</STARGET>
    <SHOBJECT/>
    <NUMAT>1</NUMAT>
    <ATOMICACTION ID="1" NAME="FindLocationFromKB" VALUE="user"/>
  </SUBTASK>
  <SUBTASK ID="5" NAME="Move_to_location">
    <STARGET>user</STARGET>
    <SHOBJECT/>
    <NUMAT>2</NUMAT>
    <ATOMICACTION ID="1" NAME="InvokePathPlanner" VALUE="user"/>
    <ATOMICACTION ID="2" NAME="Navigation" VALUE="user">
      <ONFAILURE TARGET="5.1" RETRIES="2"/>
    </ATOMICACTION>
  </SUBTASK>
  <SUBTASK ID="6" NAME="Handover_object">
    <STARGET>user</STARGET>
    <SHOBJECT>water</SHOBJECT>
    <NUMAT>3</NUMAT>
    <ATOMICACTION ID="1" NAME="IdentifyUser" VALUE="user"/>
    <ATOMICACTION ID="2" NAME="HandOver" VALUE="carefully"/>
    <ATOMICACTION ID="3" NAME="StowArm" VALUE=""/>
  </SUBTASK>
</CASE>
