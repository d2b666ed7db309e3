name: table_pick_0016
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
      dimensions: [0.195728, 0.034237]
    primitive_poses:
    - position: {x: 0.425837, y: 0.346721, z: 0.097864}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder1
    primitives:
    - type: cylinder
      dimensions: [0.173639, 0.024872]
    primitive_poses:
    - position: {x: 0.46588, y: 0.08253, z: 0.086819}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.049591, 0.064429, 0.121405]
    primitive_poses:
    - position: {x: 0.511963, y: -0.247453, z: 0.060703}
      orientation: {x: 0.0, y: 0.0, z: 0.999871, w: 0.016031}
  - header: {frame_id: panda_link0}
    id: cylinder3
    primitives:
    - type: cylinder
      dimensions: [0.210032, 0.038563]
    primitive_poses:
    - position: {x: 0.626879, y: 0.081117, z: 0.105016}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
