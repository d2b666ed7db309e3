name: bookshelf_tall_0013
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
      dimensions: [0.26, 0.610435, 0.012]
    primitive_poses:
    - position: {x: 0.687782, y: 0.014733, z: 0.014849}
      orientation: {x: 0.0, y: 0.0, z: 0.100939, w: 0.994893}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.610435, 0.012]
    primitive_poses:
    - position: {x: 0.687782, y: 0.014733, z: 0.275159}
      orientation: {x: 0.0, y: 0.0, z: 0.100939, w: 0.994893}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.610435, 0.012]
    primitive_poses:
    - position: {x: 0.687782, y: 0.014733, z: 0.503355}
      orientation: {x: 0.0, y: 0.0, z: 0.100939, w: 0.994893}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.610435, 0.012]
    primitive_poses:
    - position: {x: 0.687782, y: 0.014733, z: 0.742648}
      orientation: {x: 0.0, y: 0.0, z: 0.100939, w: 0.994893}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.610435, 0.012]
    primitive_poses:
    - position: {x: 0.687782, y: 0.014733, z: 1.00234}
      orientation: {x: 0.0, y: 0.0, z: 0.100939, w: 0.994893}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.00834]
    primitive_poses:
    - position: {x: 0.625274, y: 0.319609, z: 0.50417}
      orientation: {x: 0.0, y: 0.0, z: 0.100939, w: 0.994893}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.00834]
    primitive_poses:
    - position: {x: 0.750289, y: -0.290143, z: 0.50417}
      orientation: {x: 0.0, y: 0.0, z: 0.100939, w: 0.994893}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.634435, 1.00834]
    primitive_poses:
    - position: {x: 0.82101, y: 0.042048, z: 0.50417}
      orientation: {x: 0.0, y: 0.0, z: 0.100939, w: 0.994893}
  - header: {frame_id: panda_link0}
    id: divider
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.239292]
    primitive_poses:
    - position: {x: 0.692764, y: -0.009568, z: 0.629002}
      orientation: {x: 0.0, y: 0.0, z: 0.100939, w: 0.994893}
is_diff: false
