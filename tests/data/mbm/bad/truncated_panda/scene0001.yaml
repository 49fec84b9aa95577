world:
  collision_objects:
    - id: table
      primitives:
        - type: box
          dimensions: [0.5, 0.5,
