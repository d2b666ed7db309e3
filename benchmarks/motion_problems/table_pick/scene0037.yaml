name: table_pick_0037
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
      dimensions: [0.075002, 0.058125, 0.180105]
    primitive_poses:
    - position: {x: 0.641212, y: -0.403849, z: 0.090052}
      orientation: {x: 0.0, y: 0.0, z: -0.9036, w: 0.428378}
  - header: {frame_id: panda_link0}
    id: box1
    primitives:
    - type: box
      dimensions: [0.091433, 0.110918, 0.12798]
    primitive_poses:
    - position: {x: 0.479775, y: -0.33045, z: 0.06399}
      orientation: {x: 0.0, y: 0.0, z: -0.973783, w: 0.227481}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.097592, 0.085181, 0.207479]
    primitive_poses:
    - position: {x: 0.506582, y: 0.268537, z: 0.10374}
      orientation: {x: 0.0, y: 0.0, z: 0.999428, w: 0.033818}
  - header: {frame_id: panda_link0}
    id: cylinder3
    primitives:
    - type: cylinder
      dimensions: [0.154878, 0.029926]
    primitive_poses:
    - position: {x: 0.414974, y: 0.129306, z: 0.077439}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
