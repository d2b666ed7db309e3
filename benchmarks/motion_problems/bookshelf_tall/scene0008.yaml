name: bookshelf_tall_0008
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
      dimensions: [0.26, 0.567423, 0.012]
    primitive_poses:
    - position: {x: 0.707546, y: 0.216271, z: 0.016502}
      orientation: {x: 0.0, y: 0.0, z: 0.108113, w: 0.994139}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.567423, 0.012]
    primitive_poses:
    - position: {x: 0.707546, y: 0.216271, z: 0.239698}
      orientation: {x: 0.0, y: 0.0, z: 0.108113, w: 0.994139}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.567423, 0.012]
    primitive_poses:
    - position: {x: 0.707546, y: 0.216271, z: 0.493766}
      orientation: {x: 0.0, y: 0.0, z: 0.108113, w: 0.994139}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.567423, 0.012]
    primitive_poses:
    - position: {x: 0.707546, y: 0.216271, z: 0.771824}
      orientation: {x: 0.0, y: 0.0, z: 0.108113, w: 0.994139}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.567423, 0.012]
    primitive_poses:
    - position: {x: 0.707546, y: 0.216271, z: 1.035587}
      orientation: {x: 0.0, y: 0.0, z: 0.108113, w: 0.994139}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.041587]
    primitive_poses:
    - position: {x: 0.64527, y: 0.49921, z: 0.520794}
      orientation: {x: 0.0, y: 0.0, z: 0.108113, w: 0.994139}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.041587]
    primitive_poses:
    - position: {x: 0.769822, y: -0.066668, z: 0.520794}
      orientation: {x: 0.0, y: 0.0, z: 0.108113, w: 0.994139}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.591423, 1.041587]
    primitive_poses:
    - position: {x: 0.840367, y: 0.245506, z: 0.520794}
      orientation: {x: 0.0, y: 0.0, z: 0.108113, w: 0.994139}
is_diff: false
