name: cage_0024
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
      dimensions: [0.025, 0.025, 0.402167]
    primitive_poses:
    - position: {x: 0.356385, y: -0.149056, z: 0.201084}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.402167]
    primitive_poses:
    - position: {x: 0.356385, y: 0.171994, z: 0.201084}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.402167]
    primitive_poses:
    - position: {x: 0.768264, y: -0.149056, z: 0.201084}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.402167]
    primitive_poses:
    - position: {x: 0.768264, y: 0.171994, z: 0.201084}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.40
    primitives:
    - type: box
      dimensions: [0.436879, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.562324, y: -0.149056, z: 0.402167}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.40
    primitives:
    - type: box
      dimensions: [0.025, 0.34605, 0.025]
    primitive_poses:
    - position: {x: 0.356385, y: 0.011469, z: 0.402167}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.40
    primitives:
    - type: box
      dimensions: [0.436879, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.562324, y: 0.171994, z: 0.402167}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.40
    primitives:
    - type: box
      dimensions: [0.025, 0.34605, 0.025]
    primitive_poses:
    - position: {x: 0.768264, y: 0.011469, z: 0.402167}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.16
    primitives:
    - type: box
      dimensions: [0.436879, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.562324, y: -0.149056, z: 0.160318}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.16
    primitives:
    - type: box
      dimensions: [0.436879, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.562324, y: 0.171994, z: 0.160318}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.16
    primitives:
    - type: box
      dimensions: [0.025, 0.34605, 0.025]
    primitive_poses:
    - position: {x: 0.768264, y: 0.011469, z: 0.160318}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
