name: shelf_0013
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
      dimensions: [0.3, 0.893236, 0.02]
    primitive_poses:
    - position: {x: 0.744645, y: 0.17197, z: 0.084654}
      orientation: {x: 0.0, y: 0.0, z: 0.044245, w: 0.999021}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.893236, 0.02]
    primitive_poses:
    - position: {x: 0.744645, y: 0.17197, z: 0.407841}
      orientation: {x: 0.0, y: 0.0, z: 0.044245, w: 0.999021}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.893236, 0.02]
    primitive_poses:
    - position: {x: 0.744645, y: 0.17197, z: 0.705118}
      orientation: {x: 0.0, y: 0.0, z: 0.044245, w: 0.999021}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.715118]
    primitive_poses:
    - position: {x: 0.704278, y: 0.6268, z: 0.357559}
      orientation: {x: 0.0, y: 0.0, z: 0.044245, w: 0.999021}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.715118]
    primitive_poses:
    - position: {x: 0.785012, y: -0.28286, z: 0.357559}
      orientation: {x: 0.0, y: 0.0, z: 0.044245, w: 0.999021}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.933236, 0.715118]
    primitive_poses:
    - position: {x: 0.904019, y: 0.186115, z: 0.357559}
      orientation: {x: 0.0, y: 0.0, z: 0.044245, w: 0.999021}
is_diff: false
