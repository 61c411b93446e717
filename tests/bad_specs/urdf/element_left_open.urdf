<!-- an element left open -->
<!-- expect: malformed_xml at 5:1: malformed XML: Error reading end tag. -->
<robot name="r">
  <link name="a">
</robot>    <!-- <- -->
