<?xml version="1.0" encoding="UTF-8"?>
<!-- expect 10: atomic action 'Teleport' is not in the taxonomy -->
<CASE ID="unknown-action">
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <NUMST>1</NUMST>
  <SUBTASK ID="1" NAME="Move_to_location">
    <STARGET>kitchen</STARGET>
    <SHOBJECT/>
    <NUMAT>1</NUMAT>
    <ATOMICACTION ID="1" NAME="Teleport" VALUE="kitchen"/>
  </SUBTASK>
</CASE>
