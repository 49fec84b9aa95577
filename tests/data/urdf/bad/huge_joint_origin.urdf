<?xml version="1.0"?>
<robot name="bad">
  <link name="a"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="b"/>
  <joint name="j" type="revolute">
    <origin xyz="1e300 0 0"/>
    <parent link="a"/>
    <child link="b"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
