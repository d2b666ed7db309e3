name: bookshelf_tall_0002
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
      dimensions: [0.26, 0.588253, 0.012]
    primitive_poses:
    - position: {x: 0.738072, y: -0.03119, z: 0.043639}
      orientation: {x: 0.0, y: 0.0, z: -0.065376, w: 0.997861}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.588253, 0.012]
    primitive_poses:
    - position: {x: 0.738072, y: -0.03119, z: 0.274852}
      orientation: {x: 0.0, y: 0.0, z: -0.065376, w: 0.997861}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.588253, 0.012]
    primitive_poses:
    - position: {x: 0.738072, y: -0.03119, z: 0.520796}
      orientation: {x: 0.0, y: 0.0, z: -0.065376, w: 0.997861}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.588253, 0.012]
    primitive_poses:
    - position: {x: 0.738072, y: -0.03119, z: 0.774479}
      orientation: {x: 0.0, y: 0.0, z: -0.065376, w: 0.997861}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.588253, 0.012]
    primitive_poses:
    - position: {x: 0.738072, y: -0.03119, z: 1.020242}
      orientation: {x: 0.0, y: 0.0, z: -0.065376, w: 0.997861}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.026242]
    primitive_poses:
    - position: {x: 0.77723, y: 0.266371, z: 0.513121}
      orientation: {x: 0.0, y: 0.0, z: -0.065376, w: 0.997861}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.026242]
    primitive_poses:
    - position: {x: 0.698914, y: -0.328751, z: 0.513121}
      orientation: {x: 0.0, y: 0.0, z: -0.065376, w: 0.997861}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.612253, 1.026242]
    primitive_poses:
    - position: {x: 0.872909, y: -0.048934, z: 0.513121}
      orientation: {x: 0.0, y: 0.0, z: -0.065376, w: 0.997861}
  - header: {frame_id: panda_link0}
    id: divider
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.253683]
    primitive_poses:
    - position: {x: 0.744012, y: 0.013947, z: 0.653638}
      orientation: {x: 0.0, y: 0.0, z: -0.065376, w: 0.997861}
is_diff: false
