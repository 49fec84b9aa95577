world:
  collision_objects:
    - id: table
      primitives:
        - type: box
          dimensions: [0.5, 0.5, 0.02]
      primitive_poses:
        - position: [0.6, 0, 0.2]
          orientation: [0, 0, 0, 1]
