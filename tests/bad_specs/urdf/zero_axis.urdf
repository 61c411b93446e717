<!-- a zero axis -->
<!-- expect: urdf_zero_axis at 9:5: joint 'j' has a zero axis -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="continuous">
    <parent link="a"/>
    <child link="b"/>
    <axis xyz="0 0 0"/>    <!-- <- -->
  </joint>
</robot>
