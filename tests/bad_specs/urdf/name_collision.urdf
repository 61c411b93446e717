<!-- two link names that map to one identifier -->
<!-- expect: urdf_name_collision at 5:3: link names 'arm-1' (line 4) and 'arm_1' both map to the identifier 'arm_1' -->
<robot name="r">
  <link name="arm-1"/>
  <link name="arm_1"/>    <!-- <- -->
  <joint name="j" type="fixed">
    <parent link="arm-1"/>
    <child link="arm_1"/>
  </joint>
</robot>
