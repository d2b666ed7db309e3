name: shelf_0034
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
      dimensions: [0.3, 0.698515, 0.02]
    primitive_poses:
    - position: {x: 0.643488, y: -0.301268, z: 0.043678}
      orientation: {x: 0.0, y: 0.0, z: -0.176467, w: 0.984307}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.698515, 0.02]
    primitive_poses:
    - position: {x: 0.643488, y: -0.301268, z: 0.354311}
      orientation: {x: 0.0, y: 0.0, z: -0.176467, w: 0.984307}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.698515, 0.02]
    primitive_poses:
    - position: {x: 0.643488, y: -0.301268, z: 0.644335}
      orientation: {x: 0.0, y: 0.0, z: -0.176467, w: 0.984307}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.654335]
    primitive_poses:
    - position: {x: 0.768293, y: 0.035614, z: 0.327168}
      orientation: {x: 0.0, y: 0.0, z: -0.176467, w: 0.984307}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.654335]
    primitive_poses:
    - position: {x: 0.518684, y: -0.63815, z: 0.327168}
      orientation: {x: 0.0, y: 0.0, z: -0.176467, w: 0.984307}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.738515, 0.654335]
    primitive_poses:
    - position: {x: 0.793523, y: -0.356851, z: 0.327168}
      orientation: {x: 0.0, y: 0.0, z: -0.176467, w: 0.984307}
is_diff: false
