<!-- a link that is the child of two joints -->
<!-- expect: urdf_two_parents at 13:5: link 'c' is the child of joint 'j1' (line 7) and of joint 'j2'; a URDF is a tree -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <joint name="j1" type="fixed">
    <parent link="a"/>
    <child link="c"/>
  </joint>
  <joint name="j2" type="fixed">
    <parent link="b"/>
    <child link="c"/>    <!-- <- -->
  </joint>
</robot>
