name: table_pick_0012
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
    id: box0
    primitives:
    - type: box
      dimensions: [0.046413, 0.085193, 0.15506]
    primitive_poses:
    - position: {x: 0.411262, y: 0.340476, z: 0.07753}
      orientation: {x: 0.0, y: 0.0, z: -0.328761, w: 0.944413}
  - header: {frame_id: panda_link0}
    id: box1
    primitives:
    - type: box
      dimensions: [0.06137, 0.118457, 0.143958]
    primitive_poses:
    - position: {x: 0.39741, y: -0.377008, z: 0.071979}
      orientation: {x: 0.0, y: 0.0, z: 0.605077, w: 0.796167}
  - header: {frame_id: panda_link0}
    id: cylinder2
    primitives:
    - type: cylinder
      dimensions: [0.08693, 0.02328]
    primitive_poses:
    - position: {x: 0.639326, y: 0.428802, z: 0.043465}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder3
    primitives:
    - type: cylinder
      dimensions: [0.218168, 0.04101]
    primitive_poses:
    - position: {x: 0.621154, y: -0.201415, z: 0.109084}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box4
    primitives:
    - type: box
      dimensions: [0.113725, 0.047275, 0.053731]
    primitive_poses:
    - position: {x: 0.699091, y: 0.158103, z: 0.026866}
      orientation: {x: 0.0, y: 0.0, z: -0.4174, w: 0.908723}
  - header: {frame_id: panda_link0}
    id: cylinder5
    primitives:
    - type: cylinder
      dimensions: [0.125714, 0.055787]
    primitive_poses:
    - position: {x: 0.469606, y: -0.09365, z: 0.062857}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
