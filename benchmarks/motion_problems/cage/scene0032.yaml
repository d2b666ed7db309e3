name: cage_0032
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
      dimensions: [0.025, 0.025, 0.387427]
    primitive_poses:
    - position: {x: 0.361761, y: -0.241622, z: 0.193713}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.387427]
    primitive_poses:
    - position: {x: 0.361761, y: 0.184398, z: 0.193713}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.387427]
    primitive_poses:
    - position: {x: 0.752658, y: -0.241622, z: 0.193713}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.387427]
    primitive_poses:
    - position: {x: 0.752658, y: 0.184398, z: 0.193713}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.39
    primitives:
    - type: box
      dimensions: [0.415897, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.55721, y: -0.241622, z: 0.387427}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.39
    primitives:
    - type: box
      dimensions: [0.025, 0.451021, 0.025]
    primitive_poses:
    - position: {x: 0.361761, y: -0.028612, z: 0.387427}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.39
    primitives:
    - type: box
      dimensions: [0.415897, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.55721, y: 0.184398, z: 0.387427}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.39
    primitives:
    - type: box
      dimensions: [0.025, 0.451021, 0.025]
    primitive_poses:
    - position: {x: 0.752658, y: -0.028612, z: 0.387427}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.16
    primitives:
    - type: box
      dimensions: [0.415897, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.55721, y: -0.241622, z: 0.160515}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.16
    primitives:
    - type: box
      dimensions: [0.025, 0.451021, 0.025]
    primitive_poses:
    - position: {x: 0.361761, y: -0.028612, z: 0.160515}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.16
    primitives:
    - type: box
      dimensions: [0.415897, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.55721, y: 0.184398, z: 0.160515}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.16
    primitives:
    - type: box
      dimensions: [0.025, 0.451021, 0.025]
    primitive_poses:
    - position: {x: 0.752658, y: -0.028612, z: 0.160515}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
