<?xml version="1.0"?>
<robot name="bad">
  <link name="a"></link>
  <link name="b"></link>
  <link name="c"></link>
  <link name="d"></link>
  <joint name="j1" type="revolute">
    <parent link="a"/>
    <child link="b"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="c"/>
    <child link="d"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="j3" type="revolute">
    <parent link="d"/>
    <child link="c"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
