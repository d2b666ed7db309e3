name: cage_0005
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
      dimensions: [0.025, 0.025, 0.365053]
    primitive_poses:
    - position: {x: 0.272069, y: -0.33278, z: 0.182527}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.365053]
    primitive_poses:
    - position: {x: 0.272069, y: -0.026771, z: 0.182527}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.365053]
    primitive_poses:
    - position: {x: 0.651861, y: -0.33278, z: 0.182527}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.365053]
    primitive_poses:
    - position: {x: 0.651861, y: -0.026771, z: 0.182527}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.37
    primitives:
    - type: box
      dimensions: [0.404792, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.461965, y: -0.33278, z: 0.365053}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.37
    primitives:
    - type: box
      dimensions: [0.025, 0.331008, 0.025]
    primitive_poses:
    - position: {x: 0.272069, y: -0.179775, z: 0.365053}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.37
    primitives:
    - type: box
      dimensions: [0.404792, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.461965, y: -0.026771, z: 0.365053}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.37
    primitives:
    - type: box
      dimensions: [0.025, 0.331008, 0.025]
    primitive_poses:
    - position: {x: 0.651861, y: -0.179775, z: 0.365053}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.19
    primitives:
    - type: box
      dimensions: [0.404792, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.461965, y: -0.33278, z: 0.186053}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.19
    primitives:
    - type: box
      dimensions: [0.025, 0.331008, 0.025]
    primitive_poses:
    - position: {x: 0.272069, y: -0.179775, z: 0.186053}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.19
    primitives:
    - type: box
      dimensions: [0.404792, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.461965, y: -0.026771, z: 0.186053}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.19
    primitives:
    - type: box
      dimensions: [0.025, 0.331008, 0.025]
    primitive_poses:
    - position: {x: 0.651861, y: -0.179775, z: 0.186053}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
