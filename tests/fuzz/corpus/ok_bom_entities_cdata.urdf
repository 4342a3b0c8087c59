<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE robot>
<robot name="bom &amp; entities">
  <link name="&lt;a&gt;"/>
  <link name="b&#x9;c"/>
  <joint name="&#233;" type="fixed"><parent link="&lt;a&gt;"/><child link="b&#9;c"/></joint>
  <![CDATA[ ignored <link name="x"/> ]]>
  text between elements
</robot>
