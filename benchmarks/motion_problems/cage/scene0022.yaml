name: cage_0022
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
      dimensions: [0.025, 0.025, 0.396778]
    primitive_poses:
    - position: {x: 0.334432, y: -0.12913, z: 0.198389}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.396778]
    primitive_poses:
    - position: {x: 0.334432, y: 0.192287, z: 0.198389}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.396778]
    primitive_poses:
    - position: {x: 0.726947, y: -0.12913, z: 0.198389}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.396778]
    primitive_poses:
    - position: {x: 0.726947, y: 0.192287, z: 0.198389}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.40
    primitives:
    - type: box
      dimensions: [0.417515, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.530689, y: -0.12913, z: 0.396778}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.40
    primitives:
    - type: box
      dimensions: [0.025, 0.346418, 0.025]
    primitive_poses:
    - position: {x: 0.334432, y: 0.031579, z: 0.396778}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.40
    primitives:
    - type: box
      dimensions: [0.417515, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.530689, y: 0.192287, z: 0.396778}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.40
    primitives:
    - type: box
      dimensions: [0.025, 0.346418, 0.025]
    primitive_poses:
    - position: {x: 0.726947, y: 0.031579, z: 0.396778}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.20
    primitives:
    - type: box
      dimensions: [0.417515, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.530689, y: -0.12913, z: 0.195948}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.20
    primitives:
    - type: box
      dimensions: [0.417515, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.530689, y: 0.192287, z: 0.195948}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.20
    primitives:
    - type: box
      dimensions: [0.025, 0.346418, 0.025]
    primitive_poses:
    - position: {x: 0.726947, y: 0.031579, z: 0.195948}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
