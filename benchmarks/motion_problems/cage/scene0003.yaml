name: cage_0003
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
      dimensions: [0.025, 0.025, 0.411949]
    primitive_poses:
    - position: {x: 0.360062, y: -0.332023, z: 0.205975}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.411949]
    primitive_poses:
    - position: {x: 0.360062, y: 0.004849, z: 0.205975}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.411949]
    primitive_poses:
    - position: {x: 0.711142, y: -0.332023, z: 0.205975}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.411949]
    primitive_poses:
    - position: {x: 0.711142, y: 0.004849, z: 0.205975}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.41
    primitives:
    - type: box
      dimensions: [0.37608, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.535602, y: -0.332023, z: 0.411949}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.41
    primitives:
    - type: box
      dimensions: [0.025, 0.361872, 0.025]
    primitive_poses:
    - position: {x: 0.360062, y: -0.163587, z: 0.411949}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.41
    primitives:
    - type: box
      dimensions: [0.37608, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.535602, y: 0.004849, z: 0.411949}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.41
    primitives:
    - type: box
      dimensions: [0.025, 0.361872, 0.025]
    primitive_poses:
    - position: {x: 0.711142, y: -0.163587, z: 0.411949}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.27
    primitives:
    - type: box
      dimensions: [0.37608, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.535602, y: -0.332023, z: 0.267056}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.27
    primitives:
    - type: box
      dimensions: [0.025, 0.361872, 0.025]
    primitive_poses:
    - position: {x: 0.360062, y: -0.163587, z: 0.267056}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.27
    primitives:
    - type: box
      dimensions: [0.37608, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.535602, y: 0.004849, z: 0.267056}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.27
    primitives:
    - type: box
      dimensions: [0.025, 0.361872, 0.025]
    primitive_poses:
    - position: {x: 0.711142, y: -0.163587, z: 0.267056}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
