<!-- a cycle beside the tree -->
<!-- expect: urdf_cycle at 11:3: joint 'j2' closes a cycle of links: b -> c -> b -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <joint name="j1" type="fixed">
    <parent link="b"/>
    <child link="c"/>
  </joint>
  <joint name="j2" type="fixed">    <!-- <- -->
    <parent link="c"/>
    <child link="b"/>
  </joint>
</robot>
