<?xml version="1.0" encoding="UTF-8"?>
<!-- expect 6: feature Time has TYPE time but value 'late' -->
<CASE ID="bad-feature-value">
  <CTASKCATEGORY>Searching</CTASKCATEGORY>
  <CONTEXTINFORMATION>
    <FEATURE NAME="Time" TYPE="time">late</FEATURE>
  </CONTEXTINFORMATION>
  <NUMST>0</NUMST>
</CASE>
