<!-- two links without a parent -->
<!-- expect: urdf_two_roots at 5:3: links 'a' (line 4) and 'b' both have no parent joint; a URDF has one root link -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>    <!-- <- -->
</robot>
