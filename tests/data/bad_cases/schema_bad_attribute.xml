<?xml version="1.0" encoding="UTF-8"?>
<!-- expect 9: 'first' is not a valid value -->
<CASE ID="schema-bad-attribute">
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <NUMST>1</NUMST>
  <SUBTASK ID="1" NAME="Wait">
    <STARGET/>
    <NUMAT>1</NUMAT>
    <ATOMICACTION ID="first" NAME="Wait" VALUE="1"/>
  </SUBTASK>
</CASE>
