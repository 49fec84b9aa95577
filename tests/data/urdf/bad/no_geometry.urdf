<?xml version="1.0"?>
<robot name="bad">
  <link name="a">
    <collision>
      <origin xyz="0 0 1"/>
    </collision>
  </link>
  <link name="b"/>
  <joint name="j" type="revolute">
    <parent link="a"/>
    <child link="b"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
