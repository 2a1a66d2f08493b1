<?xml version="1.0" encoding="UTF-8"?>
<CASE ID="guide-guest-to-kitchen">
  <DESCRIPTION>Guide the guest to the kitchen</DESCRIPTION>
  <CTASKCATEGORY>Guiding</CTASKCATEGORY>
  <CHANDLINGOBJECT/>
  <COBJECTSTATE/>
  <CONTAINER/>
  <CONTEXTINFORMATION>
    <FEATURE NAME="Location" TYPE="string">living_room</FEATURE>
    <FEATURE NAME="Identity" TYPE="string">guest</FEATURE>
    <FEATURE NAME="Time" TYPE="time">18:30</FEATURE>
    <FEATURE NAME="Target" TYPE="string">kitchen</FEATURE>
    <FEATURE NAME="Noise" TYPE="string">normal</FEATURE>
  </CONTEXTINFORMATION>
  <PROVENANCE SOURCE="hand-written"/>
  <NUMST>5</NUMST>
  <SUBTASK ID="1" NAME="Find_object">
    <STARGET>guest</STARGET>
    <SHOBJECT/>
    <NUMAT>1</NUMAT>
    <ATOMICACTION ID="1" NAME="FindLocationFromKB" VALUE="guest"/>
  </SUBTASK>
  <SUBTASK ID="2" NAME="Move_to_location">
    <STARGET>guest</STARGET>
    <SHOBJECT/>
    <NUMAT>3</NUMAT>
    <ATOMICACTION ID="1" NAME="InvokePathPlanner" VALUE="guest"/>
    <ATOMICACTION ID="2" NAME="Navigation" VALUE="guest">
      <ONFAILURE TARGET="2.1" RETRIES="2"/>
    </ATOMICACTION>
    <ATOMICACTION ID="3" NAME="IdentifyUser" VALUE="guest"/>
  </SUBTASK>
  <SUBTASK ID="3" NAME="Get_command">
    <STARGET>guest</STARGET>
    <SHOBJECT/>
    <NUMAT>2</NUMAT>
    <ATOMICACTION ID="1" NAME="PromptToUserVoice" VALUE="please follow me to the kitchen"/>
    <ATOMICACTION ID="2" NAME="AskUserConfirmation" VALUE="ready?"/>
  </SUBTASK>
  <SUBTASK ID="4" NAME="Move_to_location">
    <STARGET>kitchen</STARGET>
    <SHOBJECT/>
    <NUMAT>3</NUMAT>
    <ATOMICACTION ID="1" NAME="InvokePathPlanner" VALUE="kitchen"/>
    <ATOMICACTION ID="2" NAME="Navigation" VALUE="kitchen">
      <ONFAILURE TARGET="4.1" RETRIES="2"/>
    </ATOMICACTION>
    <ATOMICACTION ID="3" NAME="Wait" VALUE="2"/>
  </SUBTASK>
  <SUBTASK ID="5" NAME="Find_object">
    <STARGET>guest</STARGET>
    <SHOBJECT/>
    <NUMAT>2</NUMAT>
    <ATOMICACTION ID="1" NAME="IdentifyUser" VALUE="guest">
      <ONFAILURE TARGET="5.1" RETRIES="2"/>
    </ATOMICACTION>
    <ATOMICACTION ID="2" NAME="PromptToUserVoice" VALUE="here is the kitchen"/>
  </SUBTASK>
</CASE>
