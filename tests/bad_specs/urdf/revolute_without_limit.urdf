<!-- a revolute joint without <limit> -->
<!-- expect: urdf_rejected at 6:3: urdfdom rejects the robot description: Joint [free] is of type REVOLUTE but it does not specify limits -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="free" type="revolute">    <!-- <- -->
    <parent link="a"/>
    <child link="b"/>
  </joint>
</robot>
