<!-- a mimic of a mimic -->
<!-- expect: urdf_mimic_not_free at 20:5: mimic joint 'm2' follows joint 'm1', which is a mimic joint itself -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <link name="d"/>
  <joint name="q" type="continuous">
    <parent link="a"/>
    <child link="b"/>
  </joint>
  <joint name="m1" type="continuous">
    <parent link="b"/>
    <child link="c"/>
    <mimic joint="q"/>
  </joint>
  <joint name="m2" type="continuous">
    <parent link="c"/>
    <child link="d"/>
    <mimic joint="m1"/>    <!-- <- -->
  </joint>
</robot>
