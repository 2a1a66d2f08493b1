<?xml version="1.0" encoding="UTF-8"?>
<CASE ID="find-water-bottle">
  <DESCRIPTION>Find my water bottle</DESCRIPTION>
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <CHANDLINGOBJECT>water</CHANDLINGOBJECT>
  <COBJECTSTATE>bottle</COBJECTSTATE>
  <CONTAINER/>
  <CONTEXTINFORMATION>
    <FEATURE NAME="Location" TYPE="string">kitchen</FEATURE>
    <FEATURE NAME="Identity" TYPE="string">daughter</FEATURE>
    <FEATURE NAME="Time" TYPE="time">12:00</FEATURE>
    <FEATURE NAME="Target" TYPE="string">kitchen</FEATURE>
    <FEATURE NAME="Noise" TYPE="string">normal</FEATURE>
  </CONTEXTINFORMATION>
  <PROVENANCE SOURCE="hand-written"/>
  <NUMST>5</NUMST>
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
    <ATOMICACTION ID="1" NAME="PromptToUserVoice" VALUE="the water is in the kitchen"/>
  </SUBTASK>
</CASE>
