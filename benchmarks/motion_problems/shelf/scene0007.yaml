name: shelf_0007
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
      dimensions: [0.3, 0.82628, 0.02]
    primitive_poses:
    - position: {x: 0.756573, y: -0.0136, z: 0.02127}
      orientation: {x: 0.0, y: 0.0, z: 0.024545, w: 0.999699}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.82628, 0.02]
    primitive_poses:
    - position: {x: 0.756573, y: -0.0136, z: 0.361521}
      orientation: {x: 0.0, y: 0.0, z: 0.024545, w: 0.999699}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.82628, 0.02]
    primitive_poses:
    - position: {x: 0.756573, y: -0.0136, z: 0.694563}
      orientation: {x: 0.0, y: 0.0, z: 0.024545, w: 0.999699}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.704563]
    primitive_poses:
    - position: {x: 0.735807, y: 0.409031, z: 0.352282}
      orientation: {x: 0.0, y: 0.0, z: 0.024545, w: 0.999699}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.704563]
    primitive_poses:
    - position: {x: 0.777339, y: -0.43623, z: 0.352282}
      orientation: {x: 0.0, y: 0.0, z: 0.024545, w: 0.999699}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.86628, 0.704563]
    primitive_poses:
    - position: {x: 0.91638, y: -0.005747, z: 0.352282}
      orientation: {x: 0.0, y: 0.0, z: 0.024545, w: 0.999699}
is_diff: false
