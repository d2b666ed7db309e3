name: shelf_0006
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
      dimensions: [0.3, 0.639712, 0.02]
    primitive_poses:
    - position: {x: 0.776928, y: 0.205833, z: 0.041996}
      orientation: {x: 0.0, y: 0.0, z: 0.074264, w: 0.997239}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.639712, 0.02]
    primitive_poses:
    - position: {x: 0.776928, y: 0.205833, z: 0.399502}
      orientation: {x: 0.0, y: 0.0, z: 0.074264, w: 0.997239}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.639712, 0.02]
    primitive_poses:
    - position: {x: 0.776928, y: 0.205833, z: 0.721523}
      orientation: {x: 0.0, y: 0.0, z: 0.074264, w: 0.997239}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.731523]
    primitive_poses:
    - position: {x: 0.72807, y: 0.53205, z: 0.365761}
      orientation: {x: 0.0, y: 0.0, z: 0.074264, w: 0.997239}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.731523]
    primitive_poses:
    - position: {x: 0.825786, y: -0.120385, z: 0.365761}
      orientation: {x: 0.0, y: 0.0, z: 0.074264, w: 0.997239}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.679712, 0.731523]
    primitive_poses:
    - position: {x: 0.935163, y: 0.229532, z: 0.365761}
      orientation: {x: 0.0, y: 0.0, z: 0.074264, w: 0.997239}
is_diff: false
