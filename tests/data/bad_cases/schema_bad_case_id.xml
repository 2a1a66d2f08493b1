<?xml version="1.0" encoding="UTF-8"?>
<!-- expect 3: The value '../escape' is not accepted by the pattern -->
<CASE ID="../escape">
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <NUMST>0</NUMST>
</CASE>
