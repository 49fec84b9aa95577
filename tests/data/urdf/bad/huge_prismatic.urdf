<?xml version="1.0"?>
<robot name="bad">
  <link name="a"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="b"/>
  <joint name="slide" type="prismatic">
    <parent link="a"/>
    <child link="b"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="5e6" effort="1" velocity="1"/>
  </joint>
</robot>
