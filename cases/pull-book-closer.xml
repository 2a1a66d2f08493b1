<?xml version="1.0" encoding="UTF-8"?>
<CASE ID="pull-book-closer">
  <DESCRIPTION>Pull the book closer</DESCRIPTION>
  <CTASKCATEGORY>Pulling</CTASKCATEGORY>
  <CHANDLINGOBJECT>book</CHANDLINGOBJECT>
  <COBJECTSTATE>box</COBJECTSTATE>
  <CONTAINER/>
  <CONTEXTINFORMATION>
    <FEATURE NAME="Location" TYPE="string">living_room</FEATURE>
    <FEATURE NAME="Identity" TYPE="string">grandmother</FEATURE>
    <FEATURE NAME="Time" TYPE="time">15:30</FEATURE>
    <FEATURE NAME="Target" TYPE="string">living_room</FEATURE>
    <FEATURE NAME="Noise" TYPE="string">calm</FEATURE>
  </CONTEXTINFORMATION>
  <PROVENANCE SOURCE="hand-written"/>
  <NUMST>4</NUMST>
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
  <SUBTASK ID="4" NAME="Pull_object">
    <STARGET/>
    <SHOBJECT>book</SHOBJECT>
    <NUMAT>4</NUMAT>
    <ATOMICACTION ID="1" NAME="PullWithArm" VALUE="0.2"/>
    <ATOMICACTION ID="2" NAME="Release" VALUE=""/>
    <ATOMICACTION ID="3" NAME="CheckStability" VALUE=""/>
    <ATOMICACTION ID="4" NAME="StowArm" VALUE=""/>
  </SUBTASK>
</CASE>
