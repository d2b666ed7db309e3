name: cage_0019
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
      dimensions: [0.025, 0.025, 0.391625]
    primitive_poses:
    - position: {x: 0.295158, y: -0.344572, z: 0.195812}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.391625]
    primitive_poses:
    - position: {x: 0.295158, y: 0.03607, z: 0.195812}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.391625]
    primitive_poses:
    - position: {x: 0.650949, y: -0.344572, z: 0.195812}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.391625]
    primitive_poses:
    - position: {x: 0.650949, y: 0.03607, z: 0.195812}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.39
    primitives:
    - type: box
      dimensions: [0.380791, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.473054, y: -0.344572, z: 0.391625}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.39
    primitives:
    - type: box
      dimensions: [0.025, 0.405641, 0.025]
    primitive_poses:
    - position: {x: 0.295158, y: -0.154251, z: 0.391625}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.39
    primitives:
    - type: box
      dimensions: [0.380791, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.473054, y: 0.03607, z: 0.391625}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.39
    primitives:
    - type: box
      dimensions: [0.025, 0.405641, 0.025]
    primitive_poses:
    - position: {x: 0.650949, y: -0.154251, z: 0.391625}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
