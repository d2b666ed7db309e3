name: shelf_0035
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
      dimensions: [0.3, 0.807045, 0.02]
    primitive_poses:
    - position: {x: 0.716679, y: -0.355797, z: 0.066788}
      orientation: {x: 0.0, y: 0.0, z: -0.151358, w: 0.988479}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.807045, 0.02]
    primitive_poses:
    - position: {x: 0.716679, y: -0.355797, z: 0.441192}
      orientation: {x: 0.0, y: 0.0, z: -0.151358, w: 0.988479}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.807045, 0.02]
    primitive_poses:
    - position: {x: 0.716679, y: -0.355797, z: 0.746078}
      orientation: {x: 0.0, y: 0.0, z: -0.151358, w: 0.988479}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.756078]
    primitive_poses:
    - position: {x: 0.840417, y: 0.038779, z: 0.378039}
      orientation: {x: 0.0, y: 0.0, z: -0.151358, w: 0.988479}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.756078]
    primitive_poses:
    - position: {x: 0.592942, y: -0.750372, z: 0.378039}
      orientation: {x: 0.0, y: 0.0, z: -0.151358, w: 0.988479}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.847045, 0.756078]
    primitive_poses:
    - position: {x: 0.869348, y: -0.403673, z: 0.378039}
      orientation: {x: 0.0, y: 0.0, z: -0.151358, w: 0.988479}
is_diff: false
