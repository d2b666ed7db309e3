name: cage_0027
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
      dimensions: [0.025, 0.025, 0.412147]
    primitive_poses:
    - position: {x: 0.321301, y: -0.224562, z: 0.206074}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.412147]
    primitive_poses:
    - position: {x: 0.321301, y: 0.19097, z: 0.206074}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.412147]
    primitive_poses:
    - position: {x: 0.685315, y: -0.224562, z: 0.206074}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.412147]
    primitive_poses:
    - position: {x: 0.685315, y: 0.19097, z: 0.206074}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.41
    primitives:
    - type: box
      dimensions: [0.389014, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.503308, y: -0.224562, z: 0.412147}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.41
    primitives:
    - type: box
      dimensions: [0.025, 0.440532, 0.025]
    primitive_poses:
    - position: {x: 0.321301, y: -0.016796, z: 0.412147}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.41
    primitives:
    - type: box
      dimensions: [0.389014, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.503308, y: 0.19097, z: 0.412147}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.41
    primitives:
    - type: box
      dimensions: [0.025, 0.440532, 0.025]
    primitive_poses:
    - position: {x: 0.685315, y: -0.016796, z: 0.412147}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
