name: cage_0016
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
      dimensions: [0.025, 0.025, 0.389651]
    primitive_poses:
    - position: {x: 0.357708, y: 0.008455, z: 0.194825}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.389651]
    primitive_poses:
    - position: {x: 0.357708, y: 0.332407, z: 0.194825}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.389651]
    primitive_poses:
    - position: {x: 0.678481, y: 0.008455, z: 0.194825}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.389651]
    primitive_poses:
    - position: {x: 0.678481, y: 0.332407, z: 0.194825}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.39
    primitives:
    - type: box
      dimensions: [0.345773, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.518094, y: 0.008455, z: 0.389651}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.39
    primitives:
    - type: box
      dimensions: [0.025, 0.348952, 0.025]
    primitive_poses:
    - position: {x: 0.357708, y: 0.170431, z: 0.389651}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.39
    primitives:
    - type: box
      dimensions: [0.345773, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.518094, y: 0.332407, z: 0.389651}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.39
    primitives:
    - type: box
      dimensions: [0.025, 0.348952, 0.025]
    primitive_poses:
    - position: {x: 0.678481, y: 0.170431, z: 0.389651}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.24
    primitives:
    - type: box
      dimensions: [0.345773, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.518094, y: 0.008455, z: 0.242523}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.24
    primitives:
    - type: box
      dimensions: [0.025, 0.348952, 0.025]
    primitive_poses:
    - position: {x: 0.357708, y: 0.170431, z: 0.242523}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.24
    primitives:
    - type: box
      dimensions: [0.345773, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.518094, y: 0.332407, z: 0.242523}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
