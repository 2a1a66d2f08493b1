<?xml version="1.0" encoding="UTF-8"?>
<!-- expect 6: sub-task 'Juggle_objects' is not in the taxonomy -->
<CASE ID="unknown-subtask">
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <NUMST>1</NUMST>
  <SUBTASK ID="1" NAME="Juggle_objects">
    <STARGET>kitchen</STARGET>
    <SHOBJECT/>
    <NUMAT>1</NUMAT>
    <ATOMICACTION ID="1" NAME="Wait" VALUE="1"/>
  </SUBTASK>
</CASE>
