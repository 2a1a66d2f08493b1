<?xml version="1.0" encoding="UTF-8"?>
<!-- valid: a multi-level case whose sub-task 2 stands for another case -->
<CASE ID="good-parent">
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <NUMST>2</NUMST>
  <SUBTASK ID="1" NAME="Find_object" CASEREF="good-child"/>
  <SUBTASK ID="2" NAME="Wait">
    <STARGET/>
    <SHOBJECT/>
    <NUMAT>1</NUMAT>
    <ATOMICACTION ID="1" NAME="Wait" VALUE="1"/>
  </SUBTASK>
</CASE>
