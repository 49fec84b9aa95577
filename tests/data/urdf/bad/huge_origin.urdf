<?xml version="1.0"?>
<robot name="bad">
  <link name="a">
    <collision>
      <origin xyz="0 0 -2e6"/>
      <geometry><sphere radius="0.1"/></geometry>
    </collision>
  </link>
  <link name="b"/>
  <joint name="j" type="revolute">
    <parent link="a"/>
    <child link="b"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
