name: box_0020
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
      dimensions: [0.264039, 0.303468, 0.015]
    primitive_poses:
    - position: {x: 0.524036, y: 0.068085, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: 0.18151, w: 0.983389}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.303468, 0.217104]
    primitive_poses:
    - position: {x: 0.407721, y: 0.023633, z: 0.108552}
      orientation: {x: 0.0, y: 0.0, z: 0.18151, w: 0.983389}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.303468, 0.217104]
    primitive_poses:
    - position: {x: 0.640351, y: 0.112537, z: 0.108552}
      orientation: {x: 0.0, y: 0.0, z: 0.18151, w: 0.983389}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.234039, 0.015, 0.217104]
    primitive_poses:
    - position: {x: 0.575526, y: -0.066645, z: 0.108552}
      orientation: {x: 0.0, y: 0.0, z: 0.18151, w: 0.983389}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.234039, 0.015, 0.217104]
    primitive_poses:
    - position: {x: 0.472546, y: 0.202815, z: 0.108552}
      orientation: {x: 0.0, y: 0.0, z: 0.18151, w: 0.983389}
is_diff: false
