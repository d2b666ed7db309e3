# A cone is a valid MoveIt primitive that the loader does not support.
world:
  collision_objects:
    - id: funnel
      primitives:
        - type: cone
          dimensions: [0.2, 0.05]
      primitive_poses:
        - position: {x: 0.5, y: 0.0, z: 0.2}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
