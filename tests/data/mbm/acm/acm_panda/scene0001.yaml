# Made for the converter's test mbm_convert_allowed_collisions (docs/mbm.md, "Allowed
# collisions"), not a MotionBenchMaker problem. Enabled (allowed) in the matrix: panda_hand with
# table, with pole (two primitives: pole and pole#1) and with octomap (not a link or obstacle:
# skipped, warned); panda_hand-panda_link6 (disabled by the SRDF already: left out);
# table-pole (two obstacles: left out); panda_link0-panda_link6 (not in the SRDF: kept).
# Defaults: panda_link7 allowed with everything the matrix does not decide, but table's default
# false forbids link7-table; ghost is unknown (warned).
robot_model_name: panda
world:
  collision_objects:
    - id: table
      primitives:
        - type: box
          dimensions: [0.5, 0.5, 0.02]
      primitive_poses:
        - position: [0.6, 0, 0.2]
          orientation: [0, 0, 0, 1]
    - id: pole
      primitives:
        - type: cylinder
          dimensions: [0.3, 0.02]
        - type: sphere
          dimensions: [0.04]
      primitive_poses:
        - position: [0.6, 0.3, 0.36]
          orientation: [0, 0, 0, 1]
        - position: [0.6, 0.3, 0.55]
          orientation: [0, 0, 0, 1]
allowed_collision_matrix:
  entry_names: [panda_hand, table, pole, panda_link0, panda_link6, octomap]
  entry_values:
    - enabled: [false, true, true, false, true, true]
    - enabled: [true, false, true, false, false, false]
    - enabled: [true, true, false, false, false, false]
    - enabled: [false, false, false, false, true, false]
    - enabled: [true, false, false, true, false, false]
    - enabled: [true, false, false, false, false, false]
  default_entry_names: [panda_link7, table, ghost]
  default_entry_values: [true, false, true]
