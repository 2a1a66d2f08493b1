<?xml version="1.0" encoding="UTF-8"?>
<!-- expect 5: fix the XML -->
<CASE ID="not-well-formed">
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <NUMST>0</NUMSTT>
</CASE>
