name: shelf_0025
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
      dimensions: [0.3, 0.773868, 0.02]
    primitive_poses:
    - position: {x: 0.742203, y: -0.285335, z: 0.041345}
      orientation: {x: 0.0, y: 0.0, z: -0.192334, w: 0.98133}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.773868, 0.02]
    primitive_poses:
    - position: {x: 0.742203, y: -0.285335, z: 0.351454}
      orientation: {x: 0.0, y: 0.0, z: -0.192334, w: 0.98133}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.773868, 0.02]
    primitive_poses:
    - position: {x: 0.742203, y: -0.285335, z: 0.711037}
      orientation: {x: 0.0, y: 0.0, z: -0.192334, w: 0.98133}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.721037]
    primitive_poses:
    - position: {x: 0.89204, y: 0.082232, z: 0.360518}
      orientation: {x: 0.0, y: 0.0, z: -0.192334, w: 0.98133}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.721037]
    primitive_poses:
    - position: {x: 0.592367, y: -0.652902, z: 0.360518}
      orientation: {x: 0.0, y: 0.0, z: -0.192334, w: 0.98133}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.813868, 0.721037]
    primitive_poses:
    - position: {x: 0.890366, y: -0.345732, z: 0.360518}
      orientation: {x: 0.0, y: 0.0, z: -0.192334, w: 0.98133}
is_diff: false
