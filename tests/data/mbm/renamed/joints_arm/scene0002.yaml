# Made for the converter's tests (mbm_convert_renamed_robot_groups,
# mbm_renamed_robot_groups_plan), not a MotionBenchMaker problem: the renamed Panda
# (tests/data/urdf/renamed_panda) plans its SRDF group "arm" with a finger joint absent from the start.
world:
  collision_objects:
    - id: table
      header: {frame_id: arm_base}
      primitives:
        - type: box
          dimensions: [0.5, 0.5, 0.02]
      primitive_poses:
        - position: [0.6, 0, 0.2]
          orientation: [0, 0, 0, 1]
