<?xml version="1.0"?>
<!-- The planar 3-link arm of examples/custom_sampler.cpp: link lengths 1.0, 0.8, 0.4, joints about
     z in [-pi, pi], the links as thin boxes (0.02 x 0.02) along their x axes. "tip" is the end
     of link 3; link3's origin is the example's wrist. -->
<robot name="planar_arm">
  <link name="base">
    <collision>
      <origin xyz="0 0 -0.03"/>
      <geometry><cylinder radius="0.05" length="0.02"/></geometry>
    </collision>
  </link>
  <link name="link1">
    <collision>
      <origin xyz="0.5 0 0"/>
      <geometry><box size="1.0 0.02 0.02"/></geometry>
    </collision>
  </link>
  <link name="link2">
    <collision>
      <origin xyz="0.4 0 0"/>
      <geometry><box size="0.8 0.02 0.02"/></geometry>
    </collision>
  </link>
  <link name="link3">
    <collision>
      <origin xyz="0.2 0 0"/>
      <geometry><box size="0.4 0.02 0.02"/></geometry>
    </collision>
  </link>
  <link name="tip"/>
  <joint name="joint1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="1" velocity="1"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="1.0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="1" velocity="1"/>
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.8 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="1" velocity="1"/>
  </joint>
  <joint name="tip_joint" type="fixed">
    <parent link="link3"/>
    <child link="tip"/>
    <origin xyz="0.4 0 0"/>
  </joint>
</robot>
