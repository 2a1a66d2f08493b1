<?xml version="1.0" encoding="UTF-8"?>
<CASE ID="vacuum-living-room-for-father">
  <DESCRIPTION>Vacuum the living room tonight</DESCRIPTION>
  <CTASKCATEGORY>Vacuuming</CTASKCATEGORY>
  <CHANDLINGOBJECT/>
  <COBJECTSTATE/>
  <CONTAINER/>
  <CONTEXTINFORMATION>
    <FEATURE NAME="Location" TYPE="string">bedroom</FEATURE>
    <FEATURE NAME="Identity" TYPE="string">father</FEATURE>
    <FEATURE NAME="Time" TYPE="time">22:00</FEATURE>
    <FEATURE NAME="Target" TYPE="string">living_room</FEATURE>
    <FEATURE NAME="Noise" TYPE="string">calm</FEATURE>
  </CONTEXTINFORMATION>
  <PROVENANCE SOURCE="hand-written"/>
  <NUMST>2</NUMST>
  <SUBTASK ID="1" NAME="Move_to_location">
    <STARGET>living_room</STARGET>
    <SHOBJECT/>
    <NUMAT>2</NUMAT>
    <ATOMICACTION ID="1" NAME="InvokePathPlanner" VALUE="living_room"/>
    <ATOMICACTION ID="2" NAME="Navigation" VALUE="living_room">
      <ONFAILURE TARGET="1.1" RETRIES="2"/>
    </ATOMICACTION>
  </SUBTASK>
  <SUBTASK ID="2" NAME="Clean_area">
    <STARGET>living_room</STARGET>
    <SHOBJECT/>
    <NUMAT>4</NUMAT>
    <ATOMICACTION ID="1" NAME="DetectObstacle" VALUE=""/>
    <ATOMICACTION ID="2" NAME="Vacuum" VALUE="living_room"/>
    <ATOMICACTION ID="3" NAME="CheckCoverage" VALUE="0.9">
      <ONFAILURE TARGET="2.2" RETRIES="2"/>
    </ATOMICACTION>
    <ATOMICACTION ID="4" NAME="StowArm" VALUE=""/>
  </SUBTASK>
</CASE>
