# The group gripper: arm_finger_joint1 (its <joint>) and arm_finger_joint2 (the parent joint of
# its <link> arm_rightfinger), in the URDF's order. The arm's joints are held at the start's
# values.
group_name: gripper
start_state:
  joint_state:
    name: [arm_joint1, arm_joint2, arm_joint3, arm_joint4, arm_joint5, arm_joint6, arm_joint7, arm_finger_joint2, arm_finger_joint1]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
goal_constraints:
  - joint_constraints:
      - {joint_name: arm_finger_joint2, position: 0.03}
      - {joint_name: arm_finger_joint1, position: 0.02}
