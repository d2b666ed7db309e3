name: shelf_0024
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
      dimensions: [0.3, 0.842834, 0.02]
    primitive_poses:
    - position: {x: 0.811382, y: 0.254054, z: 0.050499}
      orientation: {x: 0.0, y: 0.0, z: 0.074562, w: 0.997216}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.842834, 0.02]
    primitive_poses:
    - position: {x: 0.811382, y: 0.254054, z: 0.366379}
      orientation: {x: 0.0, y: 0.0, z: 0.074562, w: 0.997216}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.842834, 0.02]
    primitive_poses:
    - position: {x: 0.811382, y: 0.254054, z: 0.652889}
      orientation: {x: 0.0, y: 0.0, z: 0.074562, w: 0.997216}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.662889]
    primitive_poses:
    - position: {x: 0.747226, y: 0.680674, z: 0.331444}
      orientation: {x: 0.0, y: 0.0, z: 0.074562, w: 0.997216}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.662889]
    primitive_poses:
    - position: {x: 0.875537, y: -0.172567, z: 0.331444}
      orientation: {x: 0.0, y: 0.0, z: 0.074562, w: 0.997216}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.882834, 0.662889]
    primitive_poses:
    - position: {x: 0.969602, y: 0.277847, z: 0.331444}
      orientation: {x: 0.0, y: 0.0, z: 0.074562, w: 0.997216}
is_diff: false
