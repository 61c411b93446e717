<!-- two links of one name -->
<!-- expect: duplicate_name at 5:3: duplicate link name 'a' (already declared at line 4) -->
<robot name="r">
  <link name="a"/>
  <link name="a"/>    <!-- <- -->
</robot>
