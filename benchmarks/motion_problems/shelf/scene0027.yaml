name: shelf_0027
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
      dimensions: [0.3, 0.795679, 0.02]
    primitive_poses:
    - position: {x: 0.645069, y: 0.467553, z: 0.023203}
      orientation: {x: 0.0, y: 0.0, z: 0.222533, w: 0.974925}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.795679, 0.02]
    primitive_poses:
    - position: {x: 0.645069, y: 0.467553, z: 0.328312}
      orientation: {x: 0.0, y: 0.0, z: 0.222533, w: 0.974925}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.795679, 0.02]
    primitive_poses:
    - position: {x: 0.645069, y: 0.467553, z: 0.635791}
      orientation: {x: 0.0, y: 0.0, z: 0.222533, w: 0.974925}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.645791]
    primitive_poses:
    - position: {x: 0.468105, y: 0.834999, z: 0.322895}
      orientation: {x: 0.0, y: 0.0, z: 0.222533, w: 0.974925}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.645791]
    primitive_poses:
    - position: {x: 0.822033, y: 0.100107, z: 0.322895}
      orientation: {x: 0.0, y: 0.0, z: 0.222533, w: 0.974925}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.835679, 0.645791]
    primitive_poses:
    - position: {x: 0.789222, y: 0.536979, z: 0.322895}
      orientation: {x: 0.0, y: 0.0, z: 0.222533, w: 0.974925}
is_diff: false
