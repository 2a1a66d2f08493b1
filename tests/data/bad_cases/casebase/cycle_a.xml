<?xml version="1.0" encoding="UTF-8"?>
<!-- expect 6: CASEREF cycle cycle-a -> cycle-b -> cycle-a -->
<CASE ID="cycle-a">
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <NUMST>1</NUMST>
  <SUBTASK ID="1" NAME="Find_object" CASEREF="cycle-b"/>
</CASE>
