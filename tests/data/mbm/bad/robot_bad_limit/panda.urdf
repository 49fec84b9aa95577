<?xml version="1.0"?>
<robot name="panda">
  <link name="panda_link0"/>
  <link name="panda_link8"/>
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link8"/>
    <limit lower="abc" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
