<?xml version="1.0" encoding="UTF-8"?>
<!-- expect 6: refers to case 'caseref-dangling' -->
<CASE ID="refers-to-invalid">
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <NUMST>1</NUMST>
  <SUBTASK ID="1" NAME="Find_object" CASEREF="caseref-dangling"/>
</CASE>
