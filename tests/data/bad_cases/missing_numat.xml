<?xml version="1.0" encoding="UTF-8"?>
<!-- expect 6: has no NUMAT -->
<CASE ID="missing-numat">
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <NUMST>1</NUMST>
  <SUBTASK ID="1" NAME="Find_object">
    <ATOMICACTION ID="1" NAME="FindLocationFromKB" VALUE="book"/>
  </SUBTASK>
</CASE>
