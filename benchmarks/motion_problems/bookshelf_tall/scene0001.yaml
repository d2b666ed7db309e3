name: bookshelf_tall_0001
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
      dimensions: [0.26, 0.532288, 0.012]
    primitive_poses:
    - position: {x: 0.66492, y: -0.265666, z: 0.023512}
      orientation: {x: 0.0, y: 0.0, z: -0.070659, w: 0.997501}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.532288, 0.012]
    primitive_poses:
    - position: {x: 0.66492, y: -0.265666, z: 0.25181}
      orientation: {x: 0.0, y: 0.0, z: -0.070659, w: 0.997501}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.532288, 0.012]
    primitive_poses:
    - position: {x: 0.66492, y: -0.265666, z: 0.508534}
      orientation: {x: 0.0, y: 0.0, z: -0.070659, w: 0.997501}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.532288, 0.012]
    primitive_poses:
    - position: {x: 0.66492, y: -0.265666, z: 0.734441}
      orientation: {x: 0.0, y: 0.0, z: -0.070659, w: 0.997501}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.532288, 0.012]
    primitive_poses:
    - position: {x: 0.66492, y: -0.265666, z: 0.992652}
      orientation: {x: 0.0, y: 0.0, z: -0.070659, w: 0.997501}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.998652]
    primitive_poses:
    - position: {x: 0.703283, y: 0.00376, z: 0.499326}
      orientation: {x: 0.0, y: 0.0, z: -0.070659, w: 0.997501}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.998652]
    primitive_poses:
    - position: {x: 0.626557, y: -0.535092, z: 0.499326}
      orientation: {x: 0.0, y: 0.0, z: -0.070659, w: 0.997501}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.556288, 0.998652]
    primitive_poses:
    - position: {x: 0.799562, y: -0.284837, z: 0.499326}
      orientation: {x: 0.0, y: 0.0, z: -0.070659, w: 0.997501}
  - header: {frame_id: panda_link0}
    id: divider
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.225907]
    primitive_poses:
    - position: {x: 0.657396, y: -0.318503, z: 0.627487}
      orientation: {x: 0.0, y: 0.0, z: -0.070659, w: 0.997501}
is_diff: false
