<!-- a mimic of a joint that does not exist -->
<!-- expect: urdf_mimic_unknown_joint at 9:5: mimic joint 'j' follows unknown joint 'ghost' -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="continuous">
    <parent link="a"/>
    <child link="b"/>
    <mimic joint="ghost" multiplier="2"/>    <!-- <- -->
  </joint>
</robot>
