name: cage_0002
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
      dimensions: [0.025, 0.025, 0.419622]
    primitive_poses:
    - position: {x: 0.330355, y: -0.074098, z: 0.209811}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.419622]
    primitive_poses:
    - position: {x: 0.330355, y: 0.2749, z: 0.209811}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.419622]
    primitive_poses:
    - position: {x: 0.698945, y: -0.074098, z: 0.209811}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.419622]
    primitive_poses:
    - position: {x: 0.698945, y: 0.2749, z: 0.209811}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.42
    primitives:
    - type: box
      dimensions: [0.393589, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.51465, y: -0.074098, z: 0.419622}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.42
    primitives:
    - type: box
      dimensions: [0.025, 0.373998, 0.025]
    primitive_poses:
    - position: {x: 0.330355, y: 0.100401, z: 0.419622}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.42
    primitives:
    - type: box
      dimensions: [0.393589, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.51465, y: 0.2749, z: 0.419622}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.42
    primitives:
    - type: box
      dimensions: [0.025, 0.373998, 0.025]
    primitive_poses:
    - position: {x: 0.698945, y: 0.100401, z: 0.419622}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.21
    primitives:
    - type: box
      dimensions: [0.393589, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.51465, y: -0.074098, z: 0.210544}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.21
    primitives:
    - type: box
      dimensions: [0.393589, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.51465, y: 0.2749, z: 0.210544}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: roof
    primitives:
    - type: box
      dimensions: [0.209295, 0.373998, 0.01]
    primitive_poses:
    - position: {x: 0.606797, y: 0.100401, z: 0.444622}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
