name: shelf_0003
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
    id: board0
    primitives:
    - type: box
      dimensions: [0.3, 0.612478, 0.02]
    primitive_poses:
    - position: {x: 0.844856, y: 0.058477, z: 0.015995}
      orientation: {x: 0.0, y: 0.0, z: -0.037766, w: 0.999287}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.612478, 0.02]
    primitive_poses:
    - position: {x: 0.844856, y: 0.058477, z: 0.315623}
      orientation: {x: 0.0, y: 0.0, z: -0.037766, w: 0.999287}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.612478, 0.02]
    primitive_poses:
    - position: {x: 0.844856, y: 0.058477, z: 0.633049}
      orientation: {x: 0.0, y: 0.0, z: -0.037766, w: 0.999287}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.643049]
    primitive_poses:
    - position: {x: 0.868725, y: 0.373814, z: 0.321524}
      orientation: {x: 0.0, y: 0.0, z: -0.037766, w: 0.999287}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.643049]
    primitive_poses:
    - position: {x: 0.820987, y: -0.25686, z: 0.321524}
      orientation: {x: 0.0, y: 0.0, z: -0.037766, w: 0.999287}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.652478, 0.643049]
    primitive_poses:
    - position: {x: 1.0044, y: 0.0464, z: 0.321524}
      orientation: {x: 0.0, y: 0.0, z: -0.037766, w: 0.999287}
is_diff: false
