name: cage_0029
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
      dimensions: [0.025, 0.025, 0.455021]
    primitive_poses:
    - position: {x: 0.247454, y: -0.34976, z: 0.22751}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.455021]
    primitive_poses:
    - position: {x: 0.247454, y: 0.073728, z: 0.22751}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.455021]
    primitive_poses:
    - position: {x: 0.666305, y: -0.34976, z: 0.22751}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.455021]
    primitive_poses:
    - position: {x: 0.666305, y: 0.073728, z: 0.22751}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.46
    primitives:
    - type: box
      dimensions: [0.44385, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.456879, y: -0.34976, z: 0.455021}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.46
    primitives:
    - type: box
      dimensions: [0.025, 0.448488, 0.025]
    primitive_poses:
    - position: {x: 0.247454, y: -0.138016, z: 0.455021}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.46
    primitives:
    - type: box
      dimensions: [0.44385, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.456879, y: 0.073728, z: 0.455021}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.46
    primitives:
    - type: box
      dimensions: [0.025, 0.448488, 0.025]
    primitive_poses:
    - position: {x: 0.666305, y: -0.138016, z: 0.455021}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.21
    primitives:
    - type: box
      dimensions: [0.44385, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.456879, y: -0.34976, z: 0.214385}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.21
    primitives:
    - type: box
      dimensions: [0.025, 0.448488, 0.025]
    primitive_poses:
    - position: {x: 0.247454, y: -0.138016, z: 0.214385}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.21
    primitives:
    - type: box
      dimensions: [0.44385, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.456879, y: 0.073728, z: 0.214385}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.21
    primitives:
    - type: box
      dimensions: [0.025, 0.448488, 0.025]
    primitive_poses:
    - position: {x: 0.666305, y: -0.138016, z: 0.214385}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
