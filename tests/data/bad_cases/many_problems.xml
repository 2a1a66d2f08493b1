<?xml version="1.0" encoding="UTF-8"?>
<!-- expect 8: NUMST says 3 but there are 1 -->
<!-- expect 12: NUMAT says 1 but there are 2 -->
<!-- expect 13: atomic action 'Levitate' is not in the taxonomy -->
<!-- expect 15: recovery target '1.3' is not an atomic action -->
<CASE ID="many-problems">
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <NUMST>3</NUMST>
  <SUBTASK ID="1" NAME="Find_object">
    <STARGET>kitchen</STARGET>
    <SHOBJECT>cup</SHOBJECT>
    <NUMAT>1</NUMAT>
    <ATOMICACTION ID="1" NAME="Levitate" VALUE="cup"/>
    <ATOMICACTION ID="2" NAME="FindLocationFromKB" VALUE="cup">
      <ONFAILURE TARGET="1.3" RETRIES="1"/>
    </ATOMICACTION>
  </SUBTASK>
</CASE>
