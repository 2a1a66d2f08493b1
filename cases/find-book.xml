<?xml version="1.0" encoding="UTF-8"?>
<CASE ID="find-book">
  <DESCRIPTION>Where is my book?</DESCRIPTION>
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <CHANDLINGOBJECT>book</CHANDLINGOBJECT>
  <COBJECTSTATE>box</COBJECTSTATE>
  <CONTAINER/>
  <CONTEXTINFORMATION>
    <FEATURE NAME="Location" TYPE="string">bedroom</FEATURE>
    <FEATURE NAME="Identity" TYPE="string">father</FEATURE>
    <FEATURE NAME="Time" TYPE="time">20:00</FEATURE>
    <FEATURE NAME="Target" TYPE="string">living_room</FEATURE>
    <FEATURE NAME="Noise" TYPE="string">calm</FEATURE>
  </CONTEXTINFORMATION>
  <PROVENANCE SOURCE="hand-written"/>
  <NUMST>5</NUMST>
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
  <SUBTASK ID="3" NAME="Find_object">
    <STARGET>user</STARGET>
    <SHOBJECT/>
    <NUMAT>1</NUMAT>
    <ATOMICACTION ID="1" NAME="FindLocationFromKB" VALUE="user"/>
  </SUBTASK>
  <SUBTASK ID="4" NAME="Move_to_location">
    <STARGET>user</STARGET>
    <SHOBJECT/>
    <NUMAT>2</NUMAT>
    <ATOMICACTION ID="1" NAME="InvokePathPlanner" VALUE="user"/>
    <ATOMICACTION ID="2" NAME="Navigation" VALUE="user">
      <ONFAILURE TARGET="4.1" RETRIES="2"/>
    </ATOMICACTION>
  </SUBTASK>
  <SUBTASK ID="5" NAME="Get_command">
    <STARGET>user</STARGET>
    <SHOBJECT/>
    <NUMAT>1</NUMAT>
    <ATOMICACTION ID="1" NAME="PromptToUserVoice" VALUE="the book is in the living room"/>
  </SUBTASK>
</CASE>
