<!-- a joint without a <child> element: reported at the joint -->
<!-- expect: urdf_missing_attribute at 5:3: the <child> of joint 'j' needs the attribute 'link' -->
<robot name="r">
  <link name="a"/>
  <joint name="j" type="fixed">    <!-- <- -->
    <parent link="a"/>
  </joint>
</robot>
