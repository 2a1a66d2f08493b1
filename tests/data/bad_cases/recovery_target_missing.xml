<?xml version="1.0" encoding="UTF-8"?>
<!-- expect 12: recovery target '1.7' is not an atomic action of this case -->
<CASE ID="recovery-target-missing">
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <NUMST>1</NUMST>
  <SUBTASK ID="1" NAME="Move_to_location">
    <STARGET>kitchen</STARGET>
    <SHOBJECT/>
    <NUMAT>2</NUMAT>
    <ATOMICACTION ID="1" NAME="InvokePathPlanner" VALUE="kitchen"/>
    <ATOMICACTION ID="2" NAME="Navigation" VALUE="kitchen">
      <ONFAILURE TARGET="1.7" RETRIES="2"/>
    </ATOMICACTION>
  </SUBTASK>
</CASE>
