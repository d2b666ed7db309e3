name: shelf_0018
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
      dimensions: [0.3, 0.768267, 0.02]
    primitive_poses:
    - position: {x: 0.605091, y: 0.356782, z: 0.064543}
      orientation: {x: 0.0, y: 0.0, z: 0.244458, w: 0.96966}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.768267, 0.02]
    primitive_poses:
    - position: {x: 0.605091, y: 0.356782, z: 0.380721}
      orientation: {x: 0.0, y: 0.0, z: 0.244458, w: 0.96966}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.768267, 0.02]
    primitive_poses:
    - position: {x: 0.605091, y: 0.356782, z: 0.70974}
      orientation: {x: 0.0, y: 0.0, z: 0.244458, w: 0.96966}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.71974]
    primitive_poses:
    - position: {x: 0.418239, y: 0.703809, z: 0.35987}
      orientation: {x: 0.0, y: 0.0, z: 0.244458, w: 0.96966}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.71974]
    primitive_poses:
    - position: {x: 0.791943, y: 0.009755, z: 0.35987}
      orientation: {x: 0.0, y: 0.0, z: 0.244458, w: 0.96966}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.808267, 0.71974]
    primitive_poses:
    - position: {x: 0.745968, y: 0.432635, z: 0.35987}
      orientation: {x: 0.0, y: 0.0, z: 0.244458, w: 0.96966}
is_diff: false
