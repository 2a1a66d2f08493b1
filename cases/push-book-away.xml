<?xml version="1.0" encoding="UTF-8"?>
<CASE ID="push-book-away">
  <DESCRIPTION>Push the book away</DESCRIPTION>
  <CTASKCATEGORY>Pushing</CTASKCATEGORY>
  <CHANDLINGOBJECT>book</CHANDLINGOBJECT>
  <COBJECTSTATE>box</COBJECTSTATE>
  <CONTAINER/>
  <CONTEXTINFORMATION>
    <FEATURE NAME="Location" TYPE="string">living_room</FEATURE>
    <FEATURE NAME="Identity" TYPE="string">father</FEATURE>
    <FEATURE NAME="Time" TYPE="time">16:00</FEATURE>
    <FEATURE NAME="Target" TYPE="string">living_room</FEATURE>
    <FEATURE NAME="Noise" TYPE="string">calm</FEATURE>
  </CONTEXTINFORMATION>
  <PROVENANCE SOURCE="hand-written"/>
  <NUMST>3</NUMST>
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
  <SUBTASK ID="3" NAME="Push_object">
    <STARGET/>
    <SHOBJECT>book</SHOBJECT>
    <NUMAT>5</NUMAT>
    <ATOMICACTION ID="1" NAME="InvokeArmMotionPlanner" VALUE="book"/>
    <ATOMICACTION ID="2" NAME="MoveArm" VALUE="book"/>
    <ATOMICACTION ID="3" NAME="PushWithArm" VALUE="0.2">
      <ONFAILURE TARGET="3.1" RETRIES="2"/>
    </ATOMICACTION>
    <ATOMICACTION ID="4" NAME="CheckStability" VALUE=""/>
    <ATOMICACTION ID="5" NAME="StowArm" VALUE=""/>
  </SUBTASK>
</CASE>
