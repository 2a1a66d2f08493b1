<?xml version="1.0" encoding="UTF-8"?>
<!-- expect 6: NUMST says 2 but there are 1 -->
<CASE ID="numst-mismatch">
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <CHANDLINGOBJECT>book</CHANDLINGOBJECT>
  <NUMST>2</NUMST>
  <SUBTASK ID="1" NAME="Find_object">
    <STARGET>living_room</STARGET>
    <SHOBJECT>book</SHOBJECT>
    <NUMAT>1</NUMAT>
    <ATOMICACTION ID="1" NAME="FindLocationFromKB" VALUE="book"/>
  </SUBTASK>
</CASE>
