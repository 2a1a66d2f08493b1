<?xml version="1.0" encoding="UTF-8"?>
<!-- expect 12: sub-task ID 1 is used twice -->
<CASE ID="duplicate-subtask-id">
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <NUMST>2</NUMST>
  <SUBTASK ID="1" NAME="Wait">
    <STARGET/>
    <SHOBJECT/>
    <NUMAT>1</NUMAT>
    <ATOMICACTION ID="1" NAME="Wait" VALUE="1"/>
  </SUBTASK>
  <SUBTASK ID="1" NAME="Wait">
    <STARGET/>
    <SHOBJECT/>
    <NUMAT>1</NUMAT>
    <ATOMICACTION ID="1" NAME="Wait" VALUE="1"/>
  </SUBTASK>
</CASE>
