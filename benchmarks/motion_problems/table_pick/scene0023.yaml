name: table_pick_0023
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
    id: cylinder0
    primitives:
    - type: cylinder
      dimensions: [0.158832, 0.041094]
    primitive_poses:
    - position: {x: 0.671538, y: 0.326275, z: 0.079416}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box1
    primitives:
    - type: box
      dimensions: [0.092058, 0.107774, 0.213701]
    primitive_poses:
    - position: {x: 0.634505, y: -0.182097, z: 0.10685}
      orientation: {x: 0.0, y: 0.0, z: -0.861039, w: 0.508539}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.11214, 0.11246, 0.127151]
    primitive_poses:
    - position: {x: 0.413937, y: -0.449696, z: 0.063575}
      orientation: {x: 0.0, y: 0.0, z: 0.488576, w: 0.872521}
  - header: {frame_id: panda_link0}
    id: cylinder3
    primitives:
    - type: cylinder
      dimensions: [0.216588, 0.049594]
    primitive_poses:
    - position: {x: 0.426588, y: -0.158792, z: 0.108294}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
