name: cage_0004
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
      dimensions: [0.025, 0.025, 0.389207]
    primitive_poses:
    - position: {x: 0.398011, y: -0.090361, z: 0.194603}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.389207]
    primitive_poses:
    - position: {x: 0.398011, y: 0.257582, z: 0.194603}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.389207]
    primitive_poses:
    - position: {x: 0.765299, y: -0.090361, z: 0.194603}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.389207]
    primitive_poses:
    - position: {x: 0.765299, y: 0.257582, z: 0.194603}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.39
    primitives:
    - type: box
      dimensions: [0.392288, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.581655, y: -0.090361, z: 0.389207}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.39
    primitives:
    - type: box
      dimensions: [0.025, 0.372943, 0.025]
    primitive_poses:
    - position: {x: 0.398011, y: 0.083611, z: 0.389207}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.39
    primitives:
    - type: box
      dimensions: [0.392288, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.581655, y: 0.257582, z: 0.389207}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.39
    primitives:
    - type: box
      dimensions: [0.025, 0.372943, 0.025]
    primitive_poses:
    - position: {x: 0.765299, y: 0.083611, z: 0.389207}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.14
    primitives:
    - type: box
      dimensions: [0.392288, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.581655, y: -0.090361, z: 0.144033}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.14
    primitives:
    - type: box
      dimensions: [0.025, 0.372943, 0.025]
    primitive_poses:
    - position: {x: 0.398011, y: 0.083611, z: 0.144033}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.14
    primitives:
    - type: box
      dimensions: [0.392288, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.581655, y: 0.257582, z: 0.144033}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.14
    primitives:
    - type: box
      dimensions: [0.025, 0.372943, 0.025]
    primitive_poses:
    - position: {x: 0.765299, y: 0.083611, z: 0.144033}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
