name: shelf_0031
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
      dimensions: [0.3, 0.676724, 0.02]
    primitive_poses:
    - position: {x: 0.697638, y: -0.206946, z: -0.007194}
      orientation: {x: 0.0, y: 0.0, z: -0.174742, w: 0.984614}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.676724, 0.02]
    primitive_poses:
    - position: {x: 0.697638, y: -0.206946, z: 0.291968}
      orientation: {x: 0.0, y: 0.0, z: -0.174742, w: 0.984614}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.676724, 0.02]
    primitive_poses:
    - position: {x: 0.697638, y: -0.206946, z: 0.663527}
      orientation: {x: 0.0, y: 0.0, z: -0.174742, w: 0.984614}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.673527]
    primitive_poses:
    - position: {x: 0.817511, y: 0.120142, z: 0.336764}
      orientation: {x: 0.0, y: 0.0, z: -0.174742, w: 0.984614}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.673527]
    primitive_poses:
    - position: {x: 0.577764, y: -0.534034, z: 0.336764}
      orientation: {x: 0.0, y: 0.0, z: -0.174742, w: 0.984614}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.716724, 0.673527]
    primitive_poses:
    - position: {x: 0.847866, y: -0.262003, z: 0.336764}
      orientation: {x: 0.0, y: 0.0, z: -0.174742, w: 0.984614}
is_diff: false
