name: table_pick_0020
robot_model_name: panda
fixed_frame_transforms:
- header: {frame_id: panda_link0}
  child_frame_id: panda_link0
  transform:
    translation: {x: 0.0, y: 0.0, z: 0.0}
    rotation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
world:
  collision_objects:
  - header: {frame_id: panda_link0}
    id: table
    primitives:
    - type: box
      dimensions: [0.8, 1.4, 0.05]
    primitive_poses:
    - position: {x: 0.65, y: 0.0, z: -0.025}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box0
    primitives:
    - type: box
      dimensions: [0.076345, 0.068666, 0.097889]
    primitive_poses:
    - position: {x: 0.407908, y: -0.086738, z: 0.048944}
      orientation: {x: 0.0, y: 0.0, z: -0.818824, w: 0.574045}
  - header: {frame_id: panda_link0}
    id: box1
    primitives:
    - type: box
      dimensions: [0.082965, 0.085859, 0.169322]
    primitive_poses:
    - position: {x: 0.461779, y: -0.322155, z: 0.084661}
      orientation: {x: 0.0, y: 0.0, z: 0.914153, w: 0.405369}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.072063, 0.068211, 0.109712]
    primitive_poses:
    - position: {x: 0.489093, y: 0.053457, z: 0.054856}
      orientation: {x: 0.0, y: 0.0, z: 0.556177, w: 0.831064}
  - header: {frame_id: panda_link0}
    id: cylinder3
    primitives:
    - type: cylinder
      dimensions: [0.172343, 0.026016]
    primitive_poses:
    - position: {x: 0.486308, y: 0.333667, z: 0.086172}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder4
    primitives:
    - type: cylinder
      dimensions: [0.200125, 0.023587]
    primitive_poses:
    - position: {x: 0.66259, y: -0.156318, z: 0.100063}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box5
    primitives:
    - type: box
      dimensions: [0.056716, 0.091042, 0.08787]
    primitive_poses:
    - position: {x: 0.626467, y: -0.449472, z: 0.043935}
      orientation: {x: 0.0, y: 0.0, z: -0.57385, w: 0.81896}
is_diff: false
