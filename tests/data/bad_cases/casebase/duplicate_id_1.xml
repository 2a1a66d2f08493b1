<?xml version="1.0" encoding="UTF-8"?>
<!-- expect 3: duplicate case ID 'twice' -->
<CASE ID="twice">
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <NUMST>0</NUMST>
</CASE>
