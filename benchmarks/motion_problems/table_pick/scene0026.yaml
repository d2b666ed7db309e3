name: table_pick_0026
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
      dimensions: [0.085899, 0.116317, 0.064177]
    primitive_poses:
    - position: {x: 0.496758, y: -0.049891, z: 0.032088}
      orientation: {x: 0.0, y: 0.0, z: 0.914172, w: 0.405326}
  - header: {frame_id: panda_link0}
    id: cylinder1
    primitives:
    - type: cylinder
      dimensions: [0.13635, 0.040965]
    primitive_poses:
    - position: {x: 0.610183, y: 0.430708, z: 0.068175}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.052931, 0.060362, 0.247086]
    primitive_poses:
    - position: {x: 0.736725, y: -0.074926, z: 0.123543}
      orientation: {x: 0.0, y: 0.0, z: -0.72962, w: 0.683853}
  - header: {frame_id: panda_link0}
    id: cylinder3
    primitives:
    - type: cylinder
      dimensions: [0.121678, 0.024621]
    primitive_poses:
    - position: {x: 0.582985, y: -0.306536, z: 0.060839}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
