name: table_pick_0002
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
    id: cylinder0
    primitives:
    - type: cylinder
      dimensions: [0.188797, 0.049315]
    primitive_poses:
    - position: {x: 0.515582, y: 0.102781, z: 0.094398}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder1
    primitives:
    - type: cylinder
      dimensions: [0.18906, 0.027819]
    primitive_poses:
    - position: {x: 0.464708, y: -0.243763, z: 0.09453}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder2
    primitives:
    - type: cylinder
      dimensions: [0.156243, 0.039461]
    primitive_poses:
    - position: {x: 0.738735, y: 0.154036, z: 0.078122}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box3
    primitives:
    - type: box
      dimensions: [0.110155, 0.111578, 0.127535]
    primitive_poses:
    - position: {x: 0.575365, y: 0.392909, z: 0.063767}
      orientation: {x: 0.0, y: 0.0, z: -0.988526, w: 0.15105}
  - header: {frame_id: panda_link0}
    id: box4
    primitives:
    - type: box
      dimensions: [0.063526, 0.06217, 0.214245]
    primitive_poses:
    - position: {x: 0.376969, y: 0.245938, z: 0.107123}
      orientation: {x: 0.0, y: 0.0, z: -0.423016, w: 0.906122}
is_diff: false
