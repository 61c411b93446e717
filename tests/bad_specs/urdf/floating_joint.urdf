<!-- a floating joint -->
<!-- expect: urdf_unsupported_joint at 6:3: joint 'free' is floating; kingen reads revolute, continuous, prismatic and fixed joints -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="free" type="floating">    <!-- <- -->
    <parent link="a"/>
    <child link="b"/>
  </joint>
</robot>
