<?xml version="1.0" encoding="UTF-8"?>
<CASE ID="bring-book-to-grandmother">
  <DESCRIPTION>Bring grandmother her book</DESCRIPTION>
  <CTASKCATEGORY>Carrying</CTASKCATEGORY>
  <CHANDLINGOBJECT>book</CHANDLINGOBJECT>
  <COBJECTSTATE>box</COBJECTSTATE>
  <CONTAINER/>
  <CONTEXTINFORMATION>
    <FEATURE NAME="Location" TYPE="string">bedroom</FEATURE>
    <FEATURE NAME="Identity" TYPE="string">grandmother</FEATURE>
    <FEATURE NAME="Time" TYPE="time">10:00</FEATURE>
    <FEATURE NAME="Target" TYPE="string">living_room</FEATURE>
    <FEATURE NAME="Noise" TYPE="string">calm</FEATURE>
  </CONTEXTINFORMATION>
  <PROVENANCE SOURCE="hand-written"/>
  <NUMST>6</NUMST>
  <SUBTASK ID="1" NAME="Find_object">
    <STARGET>living_room</STARGET>
    <SHOBJECT>book</SHOBJECT>
    <NUMAT>2</NUMAT>
    <ATOMICACTION ID="1" NAME="FindLocationFromKB" VALUE="book"/>
    <ATOMICACTION ID="2" NAME="FindLocationFromVision" VALUE="far-field"/>
  </SUBTASK>
  <SUBTASK ID="2" NAME="Move_to_location">
    <STARGET>book</STARGET>
    <SHOBJECT/>
    <NUMAT>3</NUMAT>
    <ATOMICACTION ID="1" NAME="InvokePathPlanner" VALUE="book"/>
    <ATOMICACTION ID="2" NAME="Navigation" VALUE="book"/>
    <ATOMICACTION ID="3" NAME="FindLocationFromVision" VALUE="near-field">
      <ONFAILURE TARGET="2.1" RETRIES="2"/>
    </ATOMICACTION>
  </SUBTASK>
  <SUBTASK ID="3" NAME="Grasp_object">
    <STARGET/>
    <SHOBJECT>book</SHOBJECT>
    <NUMAT>6</NUMAT>
    <ATOMICACTION ID="1" NAME="CalculateGraspType" VALUE="box"/>
    <ATOMICACTION ID="2" NAME="InvokeArmMotionPlanner" VALUE="book"/>
    <ATOMICACTION ID="3" NAME="MoveArm" VALUE="book"/>
    <ATOMICACTION ID="4" NAME="PreshapeGripper" VALUE="box">
      <ONFAILURE TARGET="3.2" RETRIES="2"/>
    </ATOMICACTION>
    <ATOMICACTION ID="5" NAME="GraspBox" VALUE="book"/>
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
    <SHOBJECT>book</SHOBJECT>
    <NUMAT>3</NUMAT>
    <ATOMICACTION ID="1" NAME="IdentifyUser" VALUE="user"/>
    <ATOMICACTION ID="2" NAME="HandOver" VALUE="politely"/>
    <ATOMICACTION ID="3" NAME="StowArm" VALUE=""/>
  </SUBTASK>
</CASE>
