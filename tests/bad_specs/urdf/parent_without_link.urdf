<!-- a joint's <parent> without its link -->
<!-- expect: urdf_missing_attribute at 6:5: the <parent> of joint 'j' needs the attribute 'link' -->
<robot name="r">
  <link name="a"/>
  <joint name="j" type="fixed">
    <parent lnk="a"/>    <!-- <- -->
    <child link="b"/>
  </joint>
  <link name="b"/>
</robot>
