<!-- a lone link without a name, which urdfdom accepts (found by urdf_fuzzer: kingen stopped on an internal error) -->
<!-- expect: urdf_missing_attribute at 4:3: a <link> needs the attribute 'name' -->
<robot name="r">
  <link nave="a"/>    <!-- <- -->
</robot>
