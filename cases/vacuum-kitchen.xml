<?xml version="1.0" encoding="UTF-8"?>
<CASE ID="vacuum-kitchen">
  <DESCRIPTION>Vacuum the kitchen</DESCRIPTION>
  <CTASKCATEGORY>Vacuuming</CTASKCATEGORY>
  <CHANDLINGOBJECT/>
  <COBJECTSTATE/>
  <CONTAINER/>
  <CONTEXTINFORMATION>
    <FEATURE NAME="Location" TYPE="string">kitchen</FEATURE>
    <FEATURE NAME="Identity" TYPE="string">grandmother</FEATURE>
    <FEATURE NAME="Time" TYPE="time">09:00</FEATURE>
    <FEATURE NAME="Target" TYPE="string">kitchen</FEATURE>
    <FEATURE NAME="Noise" TYPE="string">calm</FEATURE>
  </CONTEXTINFORMATION>
  <PROVENANCE SOURCE="hand-written"/>
  <NUMST>2</NUMST>
  <SUBTASK ID="1" NAME="Move_to_location">
    <STARGET>kitchen</STARGET>
    <SHOBJECT/>
    <NUMAT>2</NUMAT>
    <ATOMICACTION ID="1" NAME="InvokePathPlanner" VALUE="kitchen"/>
    <ATOMICACTION ID="2" NAME="Navigation" VALUE="kitchen">
      <ONFAILURE TARGET="1.1" RETRIES="2"/>
    </ATOMICACTION>
  </SUBTASK>
  <SUBTASK ID="2" NAME="Clean_area">
    <STARGET>kitchen</STARGET>
    <SHOBJECT/>
    <NUMAT>4</NUMAT>
    <ATOMICACTION ID="1" NAME="DetectObstacle" VALUE=""/>
    <ATOMICACTION ID="2" NAME="Vacuum" VALUE="kitchen"/>
    <ATOMICACTION ID="3" NAME="CheckCoverage" VALUE="0.9">
      <ONFAILURE TARGET="2.2" RETRIES="2"/>
    </ATOMICACTION>
    <ATOMICACTION ID="4" NAME="StowArm" VALUE=""/>
  </SUBTASK>
</CASE>
