<?xml version="1.0" encoding="UTF-8"?>
<!-- expect 6: CASEREF cycle cycle-b -> cycle-a -> cycle-b -->
<CASE ID="cycle-b">
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <NUMST>1</NUMST>
  <SUBTASK ID="1" NAME="Find_object" CASEREF="cycle-a"/>
</CASE>
