<?xml version="1.0" encoding="UTF-8"?>
<CASE ID="vacuum-bedroom">
  <DESCRIPTION>Vacuum the bedroom</DESCRIPTION>
  <CTASKCATEGORY>Vacuuming</CTASKCATEGORY>
  <CHANDLINGOBJECT/>
  <COBJECTSTATE/>
  <CONTAINER/>
  <CONTEXTINFORMATION>
    <FEATURE NAME="Location" TYPE="string">living_room</FEATURE>
    <FEATURE NAME="Identity" TYPE="string">son</FEATURE>
    <FEATURE NAME="Time" TYPE="time">14:00</FEATURE>
    <FEATURE NAME="Target" TYPE="string">bedroom</FEATURE>
    <FEATURE NAME="Noise" TYPE="string">normal</FEATURE>
  </CONTEXTINFORMATION>
  <PROVENANCE SOURCE="hand-written"/>
  <NUMST>2</NUMST>
  <SUBTASK ID="1" NAME="Move_to_location">
    <STARGET>bedroom</STARGET>
    <SHOBJECT/>
    <NUMAT>2</NUMAT>
    <ATOMICACTION ID="1" NAME="InvokePathPlanner" VALUE="bedroom"/>
    <ATOMICACTION ID="2" NAME="Navigation" VALUE="bedroom">
      <ONFAILURE TARGET="1.1" RETRIES="2"/>
    </ATOMICACTION>
  </SUBTASK>
  <SUBTASK ID="2" NAME="Clean_area">
    <STARGET>bedroom</STARGET>
    <SHOBJECT/>
    <NUMAT>4</NUMAT>
    <ATOMICACTION ID="1" NAME="DetectObstacle" VALUE=""/>
    <ATOMICACTION ID="2" NAME="Vacuum" VALUE="bedroom"/>
    <ATOMICACTION ID="3" NAME="CheckCoverage" VALUE="0.85">
      <ONFAILURE TARGET="2.2" RETRIES="2"/>
    </ATOMICACTION>
    <ATOMICACTION ID="4" NAME="StowArm" VALUE=""/>
  </SUBTASK>
</CASE>
