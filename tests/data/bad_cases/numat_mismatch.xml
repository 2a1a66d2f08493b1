<?xml version="1.0" encoding="UTF-8"?>
<!-- expect 9: NUMAT says 3 but there are 1 -->
<CASE ID="numat-mismatch">
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <NUMST>1</NUMST>
  <SUBTASK ID="1" NAME="Find_object">
    <STARGET>living_room</STARGET>
    <SHOBJECT>book</SHOBJECT>
    <NUMAT>3</NUMAT>
    <ATOMICACTION ID="1" NAME="FindLocationFromKB" VALUE="book"/>
  </SUBTASK>
</CASE>
