<?xml version="1.0" encoding="UTF-8"?>
<!-- the first file keeps the id: no problem here -->
<CASE ID="twice">
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <NUMST>0</NUMST>
</CASE>
