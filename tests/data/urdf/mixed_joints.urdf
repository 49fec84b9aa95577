<?xml version="1.0"?>
<!-- Every supported joint type, a mimic joint, several collision bodies on one link, meshes found
     by a relative name (meshes/wedge.obj), through package_path (package://testpkg/...) and with a
     scale of one number; a visual mesh that does not exist (ignored). -->
<robot name="mixed">
  <link name="root">
    <collision><geometry><sphere radius="0.1"/></geometry></collision>
  </link>
  <link name="a">
    <visual><geometry><mesh filename="package://nowhere/visual_only.dae"/></geometry></visual>
    <collision>
      <origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.2"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.2 0"/>
      <geometry><mesh filename="meshes/wedge.obj" scale="0.1"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.2 0"/>
      <geometry><mesh filename="meshes/wedge.obj" scale="0.1 0.1 0.1"/></geometry>
    </collision>
  </link>
  <link name="b">
    <collision><geometry><mesh filename="package://testpkg/meshes/tetra.stl" scale="0.1 0.2 0.3"/></geometry></collision>
  </link>
  <link name="c">
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <link name="d"/>
  <joint name="spin" type="continuous">
    <parent link="root"/>
    <child link="a"/>
    <origin xyz="0 0 0.5" rpy="0.1 0.2 0.3"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="a"/>
    <child link="b"/>
    <origin xyz="0.3 0 0"/>
    <axis xyz="2 0 0"/>
    <limit lower="0" upper="0.5" effort="1" velocity="1"/>
    <safety_controller soft_lower_limit="0.1" soft_upper_limit="0.4" k_position="1" k_velocity="1"/>
  </joint>
  <joint name="follow" type="revolute">
    <parent link="b"/>
    <child link="c"/>
    <origin xyz="0 0 0.2" rpy="0 -0.4 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
    <mimic joint="spin" multiplier="-0.5" offset="0.2"/>
  </joint>
  <joint name="wrist" type="revolute">
    <parent link="c"/>
    <child link="d"/>
    <origin xyz="0.1 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
