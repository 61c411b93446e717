<!-- a planar joint -->
<!-- expect: urdf_unsupported_joint at 6:3: joint 'free' is planar; kingen reads revolute, continuous, prismatic and fixed joints -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="free" type="planar">    <!-- <- -->
    <parent link="a"/>
    <child link="b"/>
  </joint>
</robot>
