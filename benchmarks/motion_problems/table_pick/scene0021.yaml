name: table_pick_0021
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
      dimensions: [0.154581, 0.021703]
    primitive_poses:
    - position: {x: 0.45924, y: -0.242138, z: 0.07729}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder1
    primitives:
    - type: cylinder
      dimensions: [0.204736, 0.045715]
    primitive_poses:
    - position: {x: 0.384067, y: -0.017068, z: 0.102368}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.105066, 0.117354, 0.160321]
    primitive_poses:
    - position: {x: 0.669462, y: -0.259465, z: 0.080161}
      orientation: {x: 0.0, y: 0.0, z: 0.854643, w: 0.519217}
  - header: {frame_id: panda_link0}
    id: cylinder3
    primitives:
    - type: cylinder
      dimensions: [0.072039, 0.055733]
    primitive_poses:
    - position: {x: 0.575789, y: 0.376995, z: 0.036019}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
