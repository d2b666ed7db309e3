name: cage_0013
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
      dimensions: [0.025, 0.025, 0.403304]
    primitive_poses:
    - position: {x: 0.264477, y: -0.086189, z: 0.201652}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.403304]
    primitive_poses:
    - position: {x: 0.264477, y: 0.322603, z: 0.201652}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.403304]
    primitive_poses:
    - position: {x: 0.659783, y: -0.086189, z: 0.201652}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.403304]
    primitive_poses:
    - position: {x: 0.659783, y: 0.322603, z: 0.201652}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.40
    primitives:
    - type: box
      dimensions: [0.420306, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.46213, y: -0.086189, z: 0.403304}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.40
    primitives:
    - type: box
      dimensions: [0.025, 0.433792, 0.025]
    primitive_poses:
    - position: {x: 0.264477, y: 0.118207, z: 0.403304}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.40
    primitives:
    - type: box
      dimensions: [0.420306, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.46213, y: 0.322603, z: 0.403304}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.40
    primitives:
    - type: box
      dimensions: [0.025, 0.433792, 0.025]
    primitive_poses:
    - position: {x: 0.659783, y: 0.118207, z: 0.403304}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.20
    primitives:
    - type: box
      dimensions: [0.420306, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.46213, y: -0.086189, z: 0.197614}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.20
    primitives:
    - type: box
      dimensions: [0.025, 0.433792, 0.025]
    primitive_poses:
    - position: {x: 0.264477, y: 0.118207, z: 0.197614}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.20
    primitives:
    - type: box
      dimensions: [0.420306, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.46213, y: 0.322603, z: 0.197614}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.20
    primitives:
    - type: box
      dimensions: [0.025, 0.433792, 0.025]
    primitive_poses:
    - position: {x: 0.659783, y: 0.118207, z: 0.197614}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
