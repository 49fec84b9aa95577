<?xml version="1.0"?>
<robot name="bad">
  <link name="a"></link>
  <link name="b"></link>
  <joint name="ball" type="spherical">
    <parent link="a"/>
    <child link="b"/>
  </joint>
</robot>
