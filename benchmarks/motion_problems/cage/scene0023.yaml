name: cage_0023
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
      dimensions: [0.025, 0.025, 0.423696]
    primitive_poses:
    - position: {x: 0.438165, y: -0.355972, z: 0.211848}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.423696]
    primitive_poses:
    - position: {x: 0.438165, y: 0.081416, z: 0.211848}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.423696]
    primitive_poses:
    - position: {x: 0.756982, y: -0.355972, z: 0.211848}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.423696]
    primitive_poses:
    - position: {x: 0.756982, y: 0.081416, z: 0.211848}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.42
    primitives:
    - type: box
      dimensions: [0.343817, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.597573, y: -0.355972, z: 0.423696}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.42
    primitives:
    - type: box
      dimensions: [0.025, 0.462387, 0.025]
    primitive_poses:
    - position: {x: 0.438165, y: -0.137278, z: 0.423696}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.42
    primitives:
    - type: box
      dimensions: [0.343817, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.597573, y: 0.081416, z: 0.423696}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.42
    primitives:
    - type: box
      dimensions: [0.025, 0.462387, 0.025]
    primitive_poses:
    - position: {x: 0.756982, y: -0.137278, z: 0.423696}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
