<?xml version="1.0"?>
<robot name="bad">
  <link name="a"></link>
  <joint name="j" type="revolute">
    <parent link="a"/>
    <child link="ghost"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
