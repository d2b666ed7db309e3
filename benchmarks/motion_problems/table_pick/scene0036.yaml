name: table_pick_0036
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
    id: cylinder0
    primitives:
    - type: cylinder
      dimensions: [0.074671, 0.048153]
    primitive_poses:
    - position: {x: 0.531185, y: 0.314452, z: 0.037335}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box1
    primitives:
    - type: box
      dimensions: [0.097339, 0.091342, 0.075451]
    primitive_poses:
    - position: {x: 0.704931, y: 0.29172, z: 0.037725}
      orientation: {x: 0.0, y: 0.0, z: 0.255642, w: 0.966772}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.107525, 0.052789, 0.132592]
    primitive_poses:
    - position: {x: 0.382505, y: 0.136885, z: 0.066296}
      orientation: {x: 0.0, y: 0.0, z: 0.99427, w: 0.106898}
  - header: {frame_id: panda_link0}
    id: cylinder3
    primitives:
    - type: cylinder
      dimensions: [0.187231, 0.037909]
    primitive_poses:
    - position: {x: 0.688398, y: -0.061013, z: 0.093616}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
