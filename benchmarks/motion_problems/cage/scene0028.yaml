name: cage_0028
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
      dimensions: [0.025, 0.025, 0.490752]
    primitive_poses:
    - position: {x: 0.366724, y: -0.345592, z: 0.245376}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.490752]
    primitive_poses:
    - position: {x: 0.366724, y: -0.025181, z: 0.245376}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.490752]
    primitive_poses:
    - position: {x: 0.707975, y: -0.345592, z: 0.245376}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.490752]
    primitive_poses:
    - position: {x: 0.707975, y: -0.025181, z: 0.245376}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.49
    primitives:
    - type: box
      dimensions: [0.36625, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.537349, y: -0.345592, z: 0.490752}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.49
    primitives:
    - type: box
      dimensions: [0.025, 0.345411, 0.025]
    primitive_poses:
    - position: {x: 0.366724, y: -0.185387, z: 0.490752}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.49
    primitives:
    - type: box
      dimensions: [0.36625, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.537349, y: -0.025181, z: 0.490752}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.49
    primitives:
    - type: box
      dimensions: [0.025, 0.345411, 0.025]
    primitive_poses:
    - position: {x: 0.707975, y: -0.185387, z: 0.490752}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.23
    primitives:
    - type: box
      dimensions: [0.36625, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.537349, y: -0.345592, z: 0.230435}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.23
    primitives:
    - type: box
      dimensions: [0.025, 0.345411, 0.025]
    primitive_poses:
    - position: {x: 0.366724, y: -0.185387, z: 0.230435}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.23
    primitives:
    - type: box
      dimensions: [0.36625, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.537349, y: -0.025181, z: 0.230435}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.23
    primitives:
    - type: box
      dimensions: [0.025, 0.345411, 0.025]
    primitive_poses:
    - position: {x: 0.707975, y: -0.185387, z: 0.230435}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
