name: shelf_0004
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
      dimensions: [0.3, 0.738245, 0.02]
    primitive_poses:
    - position: {x: 0.721416, y: 0.372931, z: 0.089779}
      orientation: {x: 0.0, y: 0.0, z: 0.214834, w: 0.976651}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.738245, 0.02]
    primitive_poses:
    - position: {x: 0.721416, y: 0.372931, z: 0.384628}
      orientation: {x: 0.0, y: 0.0, z: 0.214834, w: 0.976651}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.738245, 0.02]
    primitive_poses:
    - position: {x: 0.721416, y: 0.372931, z: 0.740915}
      orientation: {x: 0.0, y: 0.0, z: 0.214834, w: 0.976651}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.750915]
    primitive_poses:
    - position: {x: 0.562323, y: 0.717058, z: 0.375457}
      orientation: {x: 0.0, y: 0.0, z: 0.214834, w: 0.976651}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.750915]
    primitive_poses:
    - position: {x: 0.880509, y: 0.028804, z: 0.375457}
      orientation: {x: 0.0, y: 0.0, z: 0.214834, w: 0.976651}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.778245, 0.750915]
    primitive_poses:
    - position: {x: 0.866647, y: 0.440073, z: 0.375457}
      orientation: {x: 0.0, y: 0.0, z: 0.214834, w: 0.976651}
is_diff: false
