# The group arm; arm_finger_joint1 held at the start's value, arm_finger_joint2 (absent from the
# start) at MoveIt's default, 0 (within its limits [0, 0.08]). No robot_model_name in the scene.
group_name: arm
start_state:
  joint_state:
    name: [arm_joint1, arm_joint2, arm_joint3, arm_joint4, arm_joint5, arm_joint6, arm_joint7, arm_finger_joint1]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.04]
goal_constraints:
  - joint_constraints:
      - {joint_name: arm_joint1, position: 0.5}
      - {joint_name: arm_joint2, position: 0.2}
      - {joint_name: arm_joint3, position: 0}
      - {joint_name: arm_joint4, position: -1.5}
      - {joint_name: arm_joint5, position: 0}
      - {joint_name: arm_joint6, position: 1.8}
      - {joint_name: arm_joint7, position: 0.7}
