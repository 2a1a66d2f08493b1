<?xml version="1.0" encoding="UTF-8"?>
<!-- valid: the case good_parent.xml's sub-task 1 stands for -->
<CASE ID="good-child">
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <NUMST>0</NUMST>
</CASE>
