<?xml version="1.0"?>
<robot name="bad">
  <link name="a"></link>
  <link name="b"></link>
  <link name="orphan"></link>
  <joint name="j" type="revolute">
    <parent link="a"/>
    <child link="b"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
