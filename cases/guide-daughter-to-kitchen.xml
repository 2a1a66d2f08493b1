<?xml version="1.0" encoding="UTF-8"?>
<CASE ID="guide-daughter-to-kitchen">
  <DESCRIPTION>Take me to the kitchen</DESCRIPTION>
  <CTASKCATEGORY>Guiding</CTASKCATEGORY>
  <CHANDLINGOBJECT/>
  <COBJECTSTATE/>
  <CONTAINER/>
  <CONTEXTINFORMATION>
    <FEATURE NAME="Location" TYPE="string">bedroom</FEATURE>
    <FEATURE NAME="Identity" TYPE="string">daughter</FEATURE>
    <FEATURE NAME="Time" TYPE="time">07:30</FEATURE>
    <FEATURE NAME="Target" TYPE="string">kitchen</FEATURE>
    <FEATURE NAME="Noise" TYPE="string">normal</FEATURE>
  </CONTEXTINFORMATION>
  <PROVENANCE SOURCE="hand-written"/>
  <NUMST>5</NUMST>
  <SUBTASK ID="1" NAME="Find_object">
    <STARGET>daughter</STARGET>
    <SHOBJECT/>
    <NUMAT>1</NUMAT>
    <ATOMICACTION ID="1" NAME="FindLocationFromKB" VALUE="daughter"/>
  </SUBTASK>
  <SUBTASK ID="2" NAME="Move_to_location">
    <STARGET>daughter</STARGET>
    <SHOBJECT/>
    <NUMAT>3</NUMAT>
    <ATOMICACTION ID="1" NAME="InvokePathPlanner" VALUE="daughter"/>
    <ATOMICACTION ID="2" NAME="Navigation" VALUE="daughter">
      <ONFAILURE TARGET="2.1" RETRIES="2"/>
    </ATOMICACTION>
    <ATOMICACTION ID="3" NAME="IdentifyUser" VALUE="daughter"/>
  </SUBTASK>
  <SUBTASK ID="3" NAME="Get_command">
    <STARGET>daughter</STARGET>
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
    <STARGET>daughter</STARGET>
    <SHOBJECT/>
    <NUMAT>2</NUMAT>
    <ATOMICACTION ID="1" NAME="IdentifyUser" VALUE="daughter">
      <ONFAILURE TARGET="5.1" RETRIES="2"/>
    </ATOMICACTION>
    <ATOMICACTION ID="2" NAME="PromptToUserVoice" VALUE="here is the kitchen"/>
  </SUBTASK>
</CASE>
