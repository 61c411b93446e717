<!-- a joint's parent link does not exist -->
<!-- expect: urdf_unknown_link at 6:5: joint 'j' names unknown parent link 'nowhere' -->
<robot name="r">
  <link name="a"/>
  <joint name="j" type="fixed">
    <parent link="nowhere"/>    <!-- <- -->
    <child link="a"/>
  </joint>
</robot>
