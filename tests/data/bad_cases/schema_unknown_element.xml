<?xml version="1.0" encoding="UTF-8"?>
<!-- expect 5: Element 'COLOUR': This element is not expected -->
<CASE ID="schema-unknown-element">
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <COLOUR>red</COLOUR>
  <NUMST>0</NUMST>
</CASE>
