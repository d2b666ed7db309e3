name: table_pick_0024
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
    id: box0
    primitives:
    - type: box
      dimensions: [0.087718, 0.102641, 0.082256]
    primitive_poses:
    - position: {x: 0.73967, y: 0.177264, z: 0.041128}
      orientation: {x: 0.0, y: 0.0, z: 0.989233, w: 0.146349}
  - header: {frame_id: panda_link0}
    id: cylinder1
    primitives:
    - type: cylinder
      dimensions: [0.100362, 0.056001]
    primitive_poses:
    - position: {x: 0.573173, y: -0.228845, z: 0.050181}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.097393, 0.057746, 0.088624]
    primitive_poses:
    - position: {x: 0.57365, y: -0.005798, z: 0.044312}
      orientation: {x: 0.0, y: 0.0, z: -0.457996, w: 0.888954}
  - header: {frame_id: panda_link0}
    id: box3
    primitives:
    - type: box
      dimensions: [0.112542, 0.119034, 0.181749]
    primitive_poses:
    - position: {x: 0.484888, y: -0.398012, z: 0.090875}
      orientation: {x: 0.0, y: 0.0, z: -0.989181, w: 0.146702}
  - header: {frame_id: panda_link0}
    id: cylinder4
    primitives:
    - type: cylinder
      dimensions: [0.188754, 0.029703]
    primitive_poses:
    - position: {x: 0.555286, y: 0.192042, z: 0.094377}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
