<?xml version="1.0"?>
<robot name="bad">
  <link name="a"></link>
  <link name="b"></link>
  <joint name="j" type="revolute">
    <parent link="a"/>
    <child link="b"/>
    <origin xyz="1 2"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
