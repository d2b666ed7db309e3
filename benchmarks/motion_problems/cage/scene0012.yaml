name: cage_0012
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
      dimensions: [0.025, 0.025, 0.397153]
    primitive_poses:
    - position: {x: 0.435742, y: -0.271602, z: 0.198577}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.397153]
    primitive_poses:
    - position: {x: 0.435742, y: 0.161134, z: 0.198577}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.397153]
    primitive_poses:
    - position: {x: 0.744103, y: -0.271602, z: 0.198577}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.397153]
    primitive_poses:
    - position: {x: 0.744103, y: 0.161134, z: 0.198577}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.40
    primitives:
    - type: box
      dimensions: [0.333361, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.589923, y: -0.271602, z: 0.397153}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.40
    primitives:
    - type: box
      dimensions: [0.025, 0.457736, 0.025]
    primitive_poses:
    - position: {x: 0.435742, y: -0.055234, z: 0.397153}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.40
    primitives:
    - type: box
      dimensions: [0.333361, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.589923, y: 0.161134, z: 0.397153}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.40
    primitives:
    - type: box
      dimensions: [0.025, 0.457736, 0.025]
    primitive_poses:
    - position: {x: 0.744103, y: -0.055234, z: 0.397153}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.24
    primitives:
    - type: box
      dimensions: [0.333361, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.589923, y: -0.271602, z: 0.239735}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.24
    primitives:
    - type: box
      dimensions: [0.025, 0.457736, 0.025]
    primitive_poses:
    - position: {x: 0.435742, y: -0.055234, z: 0.239735}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.24
    primitives:
    - type: box
      dimensions: [0.333361, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.589923, y: 0.161134, z: 0.239735}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.24
    primitives:
    - type: box
      dimensions: [0.025, 0.457736, 0.025]
    primitive_poses:
    - position: {x: 0.744103, y: -0.055234, z: 0.239735}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
