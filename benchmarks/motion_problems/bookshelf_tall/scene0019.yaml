name: bookshelf_tall_0019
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
      dimensions: [0.26, 0.577288, 0.012]
    primitive_poses:
    - position: {x: 0.611036, y: 0.442251, z: 0.034293}
      orientation: {x: 0.0, y: 0.0, z: 0.224684, w: 0.974432}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.577288, 0.012]
    primitive_poses:
    - position: {x: 0.611036, y: 0.442251, z: 0.277781}
      orientation: {x: 0.0, y: 0.0, z: 0.224684, w: 0.974432}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.577288, 0.012]
    primitive_poses:
    - position: {x: 0.611036, y: 0.442251, z: 0.532585}
      orientation: {x: 0.0, y: 0.0, z: 0.224684, w: 0.974432}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.577288, 0.012]
    primitive_poses:
    - position: {x: 0.611036, y: 0.442251, z: 0.770092}
      orientation: {x: 0.0, y: 0.0, z: 0.224684, w: 0.974432}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.577288, 0.012]
    primitive_poses:
    - position: {x: 0.611036, y: 0.442251, z: 0.997936}
      orientation: {x: 0.0, y: 0.0, z: 0.224684, w: 0.974432}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.003936]
    primitive_poses:
    - position: {x: 0.482017, y: 0.707146, z: 0.501968}
      orientation: {x: 0.0, y: 0.0, z: 0.224684, w: 0.974432}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.003936]
    primitive_poses:
    - position: {x: 0.740054, y: 0.177356, z: 0.501968}
      orientation: {x: 0.0, y: 0.0, z: 0.224684, w: 0.974432}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.601288, 1.003936]
    primitive_poses:
    - position: {x: 0.733304, y: 0.501803, z: 0.501968}
      orientation: {x: 0.0, y: 0.0, z: 0.224684, w: 0.974432}
  - header: {frame_id: panda_link0}
    id: divider
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.243488]
    primitive_poses:
    - position: {x: 0.5774, y: 0.511309, z: 0.162037}
      orientation: {x: 0.0, y: 0.0, z: 0.224684, w: 0.974432}
is_diff: false
