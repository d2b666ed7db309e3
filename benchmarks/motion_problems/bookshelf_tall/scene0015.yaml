name: bookshelf_tall_0015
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
      dimensions: [0.26, 0.6099, 0.012]
    primitive_poses:
    - position: {x: 0.588805, y: -0.428219, z: -0.001618}
      orientation: {x: 0.0, y: 0.0, z: -0.204732, w: 0.978818}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.6099, 0.012]
    primitive_poses:
    - position: {x: 0.588805, y: -0.428219, z: 0.274075}
      orientation: {x: 0.0, y: 0.0, z: -0.204732, w: 0.978818}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.6099, 0.012]
    primitive_poses:
    - position: {x: 0.588805, y: -0.428219, z: 0.508577}
      orientation: {x: 0.0, y: 0.0, z: -0.204732, w: 0.978818}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.6099, 0.012]
    primitive_poses:
    - position: {x: 0.588805, y: -0.428219, z: 0.761082}
      orientation: {x: 0.0, y: 0.0, z: -0.204732, w: 0.978818}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.6099, 0.012]
    primitive_poses:
    - position: {x: 0.588805, y: -0.428219, z: 1.036054}
      orientation: {x: 0.0, y: 0.0, z: -0.204732, w: 0.978818}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.042054]
    primitive_poses:
    - position: {x: 0.713431, y: -0.143336, z: 0.521027}
      orientation: {x: 0.0, y: 0.0, z: -0.204732, w: 0.978818}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.042054]
    primitive_poses:
    - position: {x: 0.46418, y: -0.713102, z: 0.521027}
      orientation: {x: 0.0, y: 0.0, z: -0.204732, w: 0.978818}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.6339, 1.042054]
    primitive_poses:
    - position: {x: 0.713404, y: -0.482727, z: 0.521027}
      orientation: {x: 0.0, y: 0.0, z: -0.204732, w: 0.978818}
is_diff: false
