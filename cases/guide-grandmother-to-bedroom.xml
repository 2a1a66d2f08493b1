<?xml version="1.0" encoding="UTF-8"?>
<CASE ID="guide-grandmother-to-bedroom">
  <DESCRIPTION>Take grandmother to her bedroom</DESCRIPTION>
  <CTASKCATEGORY>Guiding</CTASKCATEGORY>
  <CHANDLINGOBJECT/>
  <COBJECTSTATE/>
  <CONTAINER/>
  <CONTEXTINFORMATION>
    <FEATURE NAME="Location" TYPE="string">living_room</FEATURE>
    <FEATURE NAME="Identity" TYPE="string">grandmother</FEATURE>
    <FEATURE NAME="Time" TYPE="time">21:00</FEATURE>
    <FEATURE NAME="Target" TYPE="string">bedroom</FEATURE>
    <FEATURE NAME="Noise" TYPE="string">calm</FEATURE>
  </CONTEXTINFORMATION>
  <PROVENANCE SOURCE="hand-written"/>
  <NUMST>5</NUMST>
  <SUBTASK ID="1" NAME="Find_object">
    <STARGET>grandmother</STARGET>
    <SHOBJECT/>
    <NUMAT>1</NUMAT>
    <ATOMICACTION ID="1" NAME="FindLocationFromKB" VALUE="grandmother"/>
  </SUBTASK>
  <SUBTASK ID="2" NAME="Move_to_location">
    <STARGET>grandmother</STARGET>
    <SHOBJECT/>
    <NUMAT>3</NUMAT>
    <ATOMICACTION ID="1" NAME="InvokePathPlanner" VALUE="grandmother"/>
    <ATOMICACTION ID="2" NAME="Navigation" VALUE="grandmother">
      <ONFAILURE TARGET="2.1" RETRIES="2"/>
    </ATOMICACTION>
    <ATOMICACTION ID="3" NAME="IdentifyUser" VALUE="grandmother"/>
  </SUBTASK>
  <SUBTASK ID="3" NAME="Get_command">
    <STARGET>grandmother</STARGET>
    <SHOBJECT/>
    <NUMAT>2</NUMAT>
    <ATOMICACTION ID="1" NAME="PromptToUserVoice" VALUE="please follow me to the bedroom"/>
    <ATOMICACTION ID="2" NAME="AskUserConfirmation" VALUE="ready?"/>
  </SUBTASK>
  <SUBTASK ID="4" NAME="Move_to_location">
    <STARGET>bedroom</STARGET>
    <SHOBJECT/>
    <NUMAT>3</NUMAT>
    <ATOMICACTION ID="1" NAME="InvokePathPlanner" VALUE="bedroom"/>
    <ATOMICACTION ID="2" NAME="Navigation" VALUE="bedroom">
      <ONFAILURE TARGET="4.1" RETRIES="2"/>
    </ATOMICACTION>
    <ATOMICACTION ID="3" NAME="Wait" VALUE="2"/>
  </SUBTASK>
  <SUBTASK ID="5" NAME="Find_object">
    <STARGET>grandmother</STARGET>
    <SHOBJECT/>
    <NUMAT>2</NUMAT>
    <ATOMICACTION ID="1" NAME="IdentifyUser" VALUE="grandmother">
      <ONFAILURE TARGET="5.1" RETRIES="2"/>
    </ATOMICACTION>
    <ATOMICACTION ID="2" NAME="PromptToUserVoice" VALUE="here is the bedroom"/>
  </SUBTASK>
</CASE>
