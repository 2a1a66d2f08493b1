<?xml version="1.0" encoding="UTF-8"?>
<!-- expect 11: recovery target '2.1' points forward -->
<CASE ID="recovery-points-forward">
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <NUMST>2</NUMST>
  <SUBTASK ID="1" NAME="Find_object">
    <STARGET>kitchen</STARGET>
    <SHOBJECT>cup</SHOBJECT>
    <NUMAT>1</NUMAT>
    <ATOMICACTION ID="1" NAME="FindLocationFromKB" VALUE="cup">
      <ONFAILURE TARGET="2.1" RETRIES="1"/>
    </ATOMICACTION>
  </SUBTASK>
  <SUBTASK ID="2" NAME="Move_to_location">
    <STARGET>cup</STARGET>
    <SHOBJECT/>
    <NUMAT>1</NUMAT>
    <ATOMICACTION ID="1" NAME="InvokePathPlanner" VALUE="cup"/>
  </SUBTASK>
</CASE>
