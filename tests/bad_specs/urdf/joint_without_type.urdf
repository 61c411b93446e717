<!-- a joint without a type -->
<!-- expect: urdf_missing_attribute at 5:3: joint 'j' needs the attribute 'type' -->
<robot name="r">
  <link name="a"/>
  <joint name="j">    <!-- <- -->
    <parent link="a"/>
    <child link="b"/>
  </joint>
  <link name="b"/>
</robot>
