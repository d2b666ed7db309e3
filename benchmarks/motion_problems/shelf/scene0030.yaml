name: shelf_0030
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
    id: board0
    primitives:
    - type: box
      dimensions: [0.3, 0.645798, 0.02]
    primitive_poses:
    - position: {x: 0.80422, y: 0.036418, z: 0.024906}
      orientation: {x: 0.0, y: 0.0, z: 0.058506, w: 0.998287}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.645798, 0.02]
    primitive_poses:
    - position: {x: 0.80422, y: 0.036418, z: 0.342688}
      orientation: {x: 0.0, y: 0.0, z: 0.058506, w: 0.998287}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.645798, 0.02]
    primitive_poses:
    - position: {x: 0.80422, y: 0.036418, z: 0.707226}
      orientation: {x: 0.0, y: 0.0, z: 0.058506, w: 0.998287}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.717226]
    primitive_poses:
    - position: {x: 0.765334, y: 0.367038, z: 0.358613}
      orientation: {x: 0.0, y: 0.0, z: 0.058506, w: 0.998287}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.717226]
    primitive_poses:
    - position: {x: 0.843107, y: -0.294202, z: 0.358613}
      orientation: {x: 0.0, y: 0.0, z: 0.058506, w: 0.998287}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.685798, 0.717226]
    primitive_poses:
    - position: {x: 0.963125, y: 0.055108, z: 0.358613}
      orientation: {x: 0.0, y: 0.0, z: 0.058506, w: 0.998287}
is_diff: false
