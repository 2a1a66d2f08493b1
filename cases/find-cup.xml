<?xml version="1.0" encoding="UTF-8"?>
<CASE ID="find-cup">
  <DESCRIPTION>Find the cup</DESCRIPTION>
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <CHANDLINGOBJECT>cup</CHANDLINGOBJECT>
  <COBJECTSTATE>cup</COBJECTSTATE>
  <CONTAINER/>
  <CONTEXTINFORMATION>
    <FEATURE NAME="Location" TYPE="string">living_room</FEATURE>
    <FEATURE NAME="Identity" TYPE="string">grandmother</FEATURE>
    <FEATURE NAME="Time" TYPE="time">10:30</FEATURE>
    <FEATURE NAME="Target" TYPE="string">kitchen</FEATURE>
    <FEATURE NAME="Noise" TYPE="string">calm</FEATURE>
  </CONTEXTINFORMATION>
  <PROVENANCE SOURCE="hand-written"/>
  <NUMST>5</NUMST>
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
    <ATOMICACTION ID="1" NAME="PromptToUserVoice" VALUE="the cup is in the kitchen"/>
  </SUBTASK>
</CASE>
