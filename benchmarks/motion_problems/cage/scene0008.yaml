name: cage_0008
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
    id: post0
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.463482]
    primitive_poses:
    - position: {x: 0.367771, y: -0.345544, z: 0.231741}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.463482]
    primitive_poses:
    - position: {x: 0.367771, y: 0.061369, z: 0.231741}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.463482]
    primitive_poses:
    - position: {x: 0.670766, y: -0.345544, z: 0.231741}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.463482]
    primitive_poses:
    - position: {x: 0.670766, y: 0.061369, z: 0.231741}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.46
    primitives:
    - type: box
      dimensions: [0.327994, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.519269, y: -0.345544, z: 0.463482}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.46
    primitives:
    - type: box
      dimensions: [0.025, 0.431913, 0.025]
    primitive_poses:
    - position: {x: 0.367771, y: -0.142088, z: 0.463482}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.46
    primitives:
    - type: box
      dimensions: [0.327994, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.519269, y: 0.061369, z: 0.463482}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.46
    primitives:
    - type: box
      dimensions: [0.025, 0.431913, 0.025]
    primitive_poses:
    - position: {x: 0.670766, y: -0.142088, z: 0.463482}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.29
    primitives:
    - type: box
      dimensions: [0.327994, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.519269, y: -0.345544, z: 0.290091}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.29
    primitives:
    - type: box
      dimensions: [0.327994, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.519269, y: 0.061369, z: 0.290091}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
