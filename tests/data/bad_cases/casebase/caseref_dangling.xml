<?xml version="1.0" encoding="UTF-8"?>
<!-- expect 6: refers to case 'no-such-case', which is not in the case base -->
<CASE ID="caseref-dangling">
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <NUMST>1</NUMST>
  <SUBTASK ID="1" NAME="Find_object" CASEREF="no-such-case"/>
</CASE>
