name: cage_0006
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
      dimensions: [0.025, 0.025, 0.495655]
    primitive_poses:
    - position: {x: 0.414459, y: -0.284226, z: 0.247827}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.495655]
    primitive_poses:
    - position: {x: 0.414459, y: 0.022721, z: 0.247827}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.495655]
    primitive_poses:
    - position: {x: 0.737054, y: -0.284226, z: 0.247827}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.495655]
    primitive_poses:
    - position: {x: 0.737054, y: 0.022721, z: 0.247827}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.50
    primitives:
    - type: box
      dimensions: [0.347594, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.575756, y: -0.284226, z: 0.495655}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.50
    primitives:
    - type: box
      dimensions: [0.025, 0.331947, 0.025]
    primitive_poses:
    - position: {x: 0.414459, y: -0.130753, z: 0.495655}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.50
    primitives:
    - type: box
      dimensions: [0.347594, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.575756, y: 0.022721, z: 0.495655}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.50
    primitives:
    - type: box
      dimensions: [0.025, 0.331947, 0.025]
    primitive_poses:
    - position: {x: 0.737054, y: -0.130753, z: 0.495655}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.25
    primitives:
    - type: box
      dimensions: [0.347594, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.575756, y: -0.284226, z: 0.254105}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.25
    primitives:
    - type: box
      dimensions: [0.025, 0.331947, 0.025]
    primitive_poses:
    - position: {x: 0.414459, y: -0.130753, z: 0.254105}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.25
    primitives:
    - type: box
      dimensions: [0.347594, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.575756, y: 0.022721, z: 0.254105}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
