name: box_0025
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
    id: box_floor
    primitives:
    - type: box
      dimensions: [0.23984, 0.247909, 0.015]
    primitive_poses:
    - position: {x: 0.454449, y: -0.217397, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: -0.065875, w: 0.997828}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.247909, 0.17295]
    primitive_poses:
    - position: {x: 0.343005, y: -0.202618, z: 0.086475}
      orientation: {x: 0.0, y: 0.0, z: -0.065875, w: 0.997828}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.247909, 0.17295]
    primitive_poses:
    - position: {x: 0.565894, y: -0.232177, z: 0.086475}
      orientation: {x: 0.0, y: 0.0, z: -0.065875, w: 0.997828}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.20984, 0.015, 0.17295]
    primitive_poses:
    - position: {x: 0.43914, y: -0.332841, z: 0.086475}
      orientation: {x: 0.0, y: 0.0, z: -0.065875, w: 0.997828}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.20984, 0.015, 0.17295]
    primitive_poses:
    - position: {x: 0.469759, y: -0.101954, z: 0.086475}
      orientation: {x: 0.0, y: 0.0, z: -0.065875, w: 0.997828}
is_diff: false
