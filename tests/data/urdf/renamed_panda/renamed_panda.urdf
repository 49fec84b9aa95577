<?xml version="1.0" ?>
<!-- A renamed, re-rooted copy of data/robots/panda/panda.urdf, for the MotionBenchMaker
     converter's tests (tests/cmake/mbm_renamed_robot.cmake, docs/mbm.md): every link and joint
     renamed panda_* -> arm_*, the robot renamed renamed_panda, a new root link arm_base above
     arm_link0 (fixed joint arm_base_joint, identity origin: the geometry is the Panda's), and the
     two finger joints prismatic (0 to 0.08 m, no mimic) instead of fixed at 0.065 m: at 0.065
     they put the fingers where the Panda's fixed joints do. The meshes are the Panda's, named by
     a path relative to this file (not copied). Otherwise the Panda's file line for line. -->
<robot name="renamed_panda" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="arm_base"/>
  <joint name="arm_base_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <parent link="arm_base"/>
    <child link="arm_link0"/>
  </joint>
  <link name="arm_link0">
  	<inertial>
      <origin rpy="0 0 0" xyz="0 0 0.05"/>
       <mass value="2.9"/>
       <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="../../../../data/robots/panda/meshes/collision/link0.obj"/>
      </geometry>
      <material name="arm_white">
    		<color rgba="1. 1. 1. 1."/>
  		</material>
    </visual>
    <collision>
      <geometry>
        <mesh filename="../../../../data/robots/panda/meshes/collision/link0.obj"/>
      </geometry>
      <material name="arm_white"/>
    </collision>
  </link>
  <link name="arm_link1">
  	<inertial>
      <origin rpy="0 0 0" xyz="0 -0.04 -0.05"/>
       <mass value="2.7"/>
       <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="../../../../data/robots/panda/meshes/visual/link1.obj"/>
      </geometry>
      <material name="arm_white"/>
    </visual>
    <collision>
      <geometry>
        <mesh filename="../../../../data/robots/panda/meshes/collision/link1.obj"/>
      </geometry>
      <material name="arm_white"/>
    </collision>
  </link>
  <joint name="arm_joint1" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973"/>
    <origin rpy="0 0 0" xyz="0 0 0.333"/>
    <parent link="arm_link0"/>
    <child link="arm_link1"/>
    <axis xyz="0 0 1"/>
        <limit effort="87" lower="-2.9671" upper="2.9671" velocity="2.3925" />
  </joint>
  <link name="arm_link2">
  	<inertial>
      <origin rpy="0 0 0" xyz="0 -0.04 0.06"/>
       <mass value="2.73"/>
       <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="../../../../data/robots/panda/meshes/visual/link2.obj"/>
      </geometry>
      <material name="arm_white"/>
    </visual>
    <collision>
      <geometry>
        <mesh filename="../../../../data/robots/panda/meshes/collision/link2.obj"/>
      </geometry>
      <material name="arm_white"/>
    </collision>
  </link>
  <joint name="arm_joint2" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-1.7628" soft_upper_limit="1.7628"/>
    <origin rpy="-1.57079632679 0 0" xyz="0 0 0"/>
    <parent link="arm_link1"/>
    <child link="arm_link2"/>
    <axis xyz="0 0 1"/>
        <limit effort="87" lower="-1.8326" upper="1.8326" velocity="2.3925" />
  </joint>
  <link name="arm_link3">
	  <inertial>
      <origin rpy="0 0 0" xyz="0.01 0.01 -0.05"/>
       <mass value="2.04"/>
       <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="../../../../data/robots/panda/meshes/visual/link3.obj"/>
      </geometry>
      <material name="arm_red">
    		<color rgba="1. 1. 1. 1."/>
  		</material>
    </visual>
    <collision>
      <geometry>
        <mesh filename="../../../../data/robots/panda/meshes/collision/link3.obj"/>
      </geometry>
    </collision>
  </link>
  <joint name="arm_joint3" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973"/>
    <origin rpy="1.57079632679 0 0" xyz="0 -0.316 0"/>
    <parent link="arm_link2"/>
    <child link="arm_link3"/>
    <axis xyz="0 0 1"/>
        <limit effort="87" lower="-2.9671" upper="2.9671" velocity="2.3925" />
  </joint>
  <link name="arm_link4">
  	<inertial>
      <origin rpy="0 0 0" xyz="-0.03 0.03 0.02"/>
       <mass value="2.08"/>
       <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="../../../../data/robots/panda/meshes/visual/link4.obj"/>
      </geometry>
      <material name="arm_white"/>
    </visual>
    <collision>
      <geometry>
        <mesh filename="../../../../data/robots/panda/meshes/collision/link4.obj"/>
      </geometry>
      <material name="arm_white"/>
    </collision>
  </link>
  <joint name="arm_joint4" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-3.0718" soft_upper_limit="-0.0698"/>
    <origin rpy="1.57079632679 0 0" xyz="0.0825 0 0"/>
    <parent link="arm_link3"/>
    <child link="arm_link4"/>
    <axis xyz="0 0 1"/>
        <limit effort="87" lower="-3.1416" upper="0.0873" velocity="2.3925" />
  </joint>
  <link name="arm_link5">
  	<inertial>
      <origin rpy="0 0 0" xyz="0 0.04 -0.12"/>
       <mass value="3"/>
       <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="../../../../data/robots/panda/meshes/visual/link5.obj"/>
      </geometry>
      <material name="arm_white"/>
    </visual>
    <collision>
      <geometry>
        <mesh filename="../../../../data/robots/panda/meshes/collision/link5.obj"/>
      </geometry>
      <material name="arm_white"/>
    </collision>
  </link>
  <joint name="arm_joint5" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973"/>
    <origin rpy="-1.57079632679 0 0" xyz="-0.0825 0.384 0"/>
    <parent link="arm_link4"/>
    <child link="arm_link5"/>
    <axis xyz="0 0 1"/>
        <limit effort="12" lower="-2.9671" upper="2.9671" velocity="2.8710" />
  </joint>
  <link name="arm_link6">
  	<inertial>
      <origin rpy="0 0 0" xyz="0.04 0 0"/>
       <mass value="1.3"/>
       <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="../../../../data/robots/panda/meshes/visual/link6.obj"/>
      </geometry>
      <material name="arm_white"/>
    </visual>
    <collision>
      <geometry>
        <mesh filename="../../../../data/robots/panda/meshes/collision/link6.obj"/>
      </geometry>
      <material name="arm_white"/>
    </collision>
  </link>
  <joint name="arm_joint6" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-0.0175" soft_upper_limit="3.7525"/>
    <origin rpy="1.57079632679 0 0" xyz="0 0 0"/>
    <parent link="arm_link5"/>
    <child link="arm_link6"/>
    <axis xyz="0 0 1"/>
        <limit effort="12" lower="-0.0873" upper="3.8223" velocity="2.8710" />
  </joint>
  <link name="arm_link7">
  	<inertial>
      <origin rpy="0 0 0" xyz="0 0 0.08"/>
       <mass value=".2"/>
       <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="../../../../data/robots/panda/meshes/collision/link7.obj"/>
      </geometry>
      <material name="arm_white"/>
    </visual>
    <collision>
      <geometry>
        <mesh filename="../../../../data/robots/panda/meshes/collision/link7.obj"/>
      </geometry>
      <material name="arm_white"/>
    </collision>
  </link>
  <joint name="arm_joint7" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973"/>
    <origin rpy="1.57079632679 0 0" xyz="0.088 0 0"/>
    <parent link="arm_link6"/>
    <child link="arm_link7"/>
    <axis xyz="0 0 1"/>
        <limit effort="12" lower="-2.9671" upper="2.9671" velocity="2.8710" />
  </joint>
  <link name="arm_link8">
  	 <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
       <mass value="0.0"/>
       <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
  </link>
  <joint name="arm_joint8" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.107"/>
    <parent link="arm_link7"/>
    <child link="arm_link8"/>
    <axis xyz="0 0 0"/>
  </joint>
  <joint name="arm_hand_joint" type="fixed">
    <parent link="arm_link8"/>
    <child link="arm_hand"/>
    <origin rpy="0 0 -0.785398163397" xyz="0 0 0"/>
  </joint>
  <link name="arm_hand">
  	<inertial>
      <origin rpy="0 0 0" xyz="0 0 0.04"/>
       <mass value=".81"/>
       <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="../../../../data/robots/panda/meshes/visual/hand.obj"/>
      </geometry>
      <material name="arm_white"/>
    </visual>
    <collision>
      <geometry>
        <mesh filename="../../../../data/robots/panda/meshes/collision/hand.obj"/>
      </geometry>
      <material name="arm_white"/>
    </collision>
  </link>
  <link name="arm_leftfinger">
       <contact>
      <friction_anchor/>
      <stiffness value="30000.0"/>
      <damping value="1000.0"/>
      <spinning_friction value="0.1"/>
      <lateral_friction value="1.0"/>
    </contact>
  	<inertial>
      <origin rpy="0 0 0" xyz="0 0.01 0.02"/>
       <mass value="0.1"/>
       <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="../../../../data/robots/panda/meshes/visual/finger.obj"/>
      </geometry>
      <material name="arm_white"/>
    </visual>
    <collision>
      <geometry>
        <mesh filename="../../../../data/robots/panda/meshes/collision/finger.obj"/>
      </geometry>
      <material name="arm_white"/>
    </collision>
  </link>
  <link name="arm_rightfinger">
        <contact>
      <friction_anchor/>
      <stiffness value="30000.0"/>
      <damping value="1000.0"/>
      <spinning_friction value="0.1"/>
      <lateral_friction value="1.0"/>
    </contact>

  	<inertial>
      <origin rpy="0 0 0" xyz="0 -0.01 0.02"/>
       <mass value="0.1"/>
       <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
    <visual>
      <origin rpy="0 0 3.14159265359" xyz="0 0 0"/>
      <geometry>
        <mesh filename="../../../../data/robots/panda/meshes/visual/finger.obj"/>
      </geometry>
      <material name="arm_white"/>
    </visual>
    <collision>
      <origin rpy="0 0 3.14159265359" xyz="0 0 0"/>
      <geometry>
        <mesh filename="../../../../data/robots/panda/meshes/collision/finger.obj"/>
      </geometry>
      <material name="arm_white"/>
    </collision>
  </link>
	<joint name="arm_finger_joint1" type="prismatic">
		<parent link="arm_hand"></parent>
		<child link="arm_leftfinger"></child>
		<origin rpy="0 0 0" xyz="0 0 0.0584"></origin>
		<axis xyz="0 1 0"></axis>
		<limit effort="20" lower="0.0" upper="0.08" velocity="0.2"/>
	</joint>
	<joint name="arm_finger_joint2" type="prismatic">
		<parent link="arm_hand"></parent>
		<child link="arm_rightfinger"></child>
		<origin rpy="0 0 0" xyz="0 0 0.0584"></origin>
		<axis xyz="0 -1 0"></axis>
		<limit effort="20" lower="0.0" upper="0.08" velocity="0.2"/>
	</joint>
   <link name="arm_grasptarget">
 <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
       <mass value="0.0"/>
       <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
   </link>
   <joint name="arm_grasptarget_hand" type="fixed">
    <parent link="arm_hand"/>
    <child link="arm_grasptarget"/>
    <origin rpy="0 0 0" xyz="0 0 0.105"/>
  </joint>
  
</robot>
