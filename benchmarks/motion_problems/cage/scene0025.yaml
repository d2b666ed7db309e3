name: cage_0025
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
      dimensions: [0.025, 0.025, 0.373843]
    primitive_poses:
    - position: {x: 0.315909, y: -0.24485, z: 0.186921}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.373843]
    primitive_poses:
    - position: {x: 0.315909, y: 0.196588, z: 0.186921}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.373843]
    primitive_poses:
    - position: {x: 0.708596, y: -0.24485, z: 0.186921}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.373843]
    primitive_poses:
    - position: {x: 0.708596, y: 0.196588, z: 0.186921}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.37
    primitives:
    - type: box
      dimensions: [0.417687, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.512252, y: -0.24485, z: 0.373843}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.37
    primitives:
    - type: box
      dimensions: [0.025, 0.466439, 0.025]
    primitive_poses:
    - position: {x: 0.315909, y: -0.024131, z: 0.373843}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.37
    primitives:
    - type: box
      dimensions: [0.417687, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.512252, y: 0.196588, z: 0.373843}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.37
    primitives:
    - type: box
      dimensions: [0.025, 0.466439, 0.025]
    primitive_poses:
    - position: {x: 0.708596, y: -0.024131, z: 0.373843}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.22
    primitives:
    - type: box
      dimensions: [0.417687, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.512252, y: -0.24485, z: 0.22031}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.22
    primitives:
    - type: box
      dimensions: [0.417687, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.512252, y: 0.196588, z: 0.22031}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
