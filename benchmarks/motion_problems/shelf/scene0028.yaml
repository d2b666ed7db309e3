name: shelf_0028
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
      dimensions: [0.3, 0.668663, 0.02]
    primitive_poses:
    - position: {x: 0.705198, y: -0.11546, z: -0.001423}
      orientation: {x: 0.0, y: 0.0, z: -0.004872, w: 0.999988}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.668663, 0.02]
    primitive_poses:
    - position: {x: 0.705198, y: -0.11546, z: 0.320753}
      orientation: {x: 0.0, y: 0.0, z: -0.004872, w: 0.999988}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.668663, 0.02]
    primitive_poses:
    - position: {x: 0.705198, y: -0.11546, z: 0.634498}
      orientation: {x: 0.0, y: 0.0, z: -0.004872, w: 0.999988}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.644498]
    primitive_poses:
    - position: {x: 0.708553, y: 0.228855, z: 0.322249}
      orientation: {x: 0.0, y: 0.0, z: -0.004872, w: 0.999988}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.644498]
    primitive_poses:
    - position: {x: 0.701843, y: -0.459776, z: 0.322249}
      orientation: {x: 0.0, y: 0.0, z: -0.004872, w: 0.999988}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.708663, 0.644498]
    primitive_poses:
    - position: {x: 0.865191, y: -0.117019, z: 0.322249}
      orientation: {x: 0.0, y: 0.0, z: -0.004872, w: 0.999988}
is_diff: false
