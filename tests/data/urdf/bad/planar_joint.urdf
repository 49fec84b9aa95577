<?xml version="1.0"?>
<robot name="bad">
  <link name="a"></link>
  <link name="b"></link>
  <joint name="slide2d" type="planar">
    <parent link="a"/>
    <child link="b"/>
  </joint>
</robot>
