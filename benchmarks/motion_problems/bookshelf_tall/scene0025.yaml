name: bookshelf_tall_0025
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
      dimensions: [0.26, 0.527496, 0.012]
    primitive_poses:
    - position: {x: 0.740982, y: 0.106281, z: 0.005307}
      orientation: {x: 0.0, y: 0.0, z: 0.088962, w: 0.996035}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.527496, 0.012]
    primitive_poses:
    - position: {x: 0.740982, y: 0.106281, z: 0.263645}
      orientation: {x: 0.0, y: 0.0, z: 0.088962, w: 0.996035}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.527496, 0.012]
    primitive_poses:
    - position: {x: 0.740982, y: 0.106281, z: 0.531619}
      orientation: {x: 0.0, y: 0.0, z: 0.088962, w: 0.996035}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.527496, 0.012]
    primitive_poses:
    - position: {x: 0.740982, y: 0.106281, z: 0.769782}
      orientation: {x: 0.0, y: 0.0, z: 0.088962, w: 0.996035}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.527496, 0.012]
    primitive_poses:
    - position: {x: 0.740982, y: 0.106281, z: 1.038642}
      orientation: {x: 0.0, y: 0.0, z: 0.088962, w: 0.996035}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.044642]
    primitive_poses:
    - position: {x: 0.693178, y: 0.371759, z: 0.522321}
      orientation: {x: 0.0, y: 0.0, z: 0.088962, w: 0.996035}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.044642]
    primitive_poses:
    - position: {x: 0.788787, y: -0.159198, z: 0.522321}
      orientation: {x: 0.0, y: 0.0, z: 0.088962, w: 0.996035}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.551496, 1.044642]
    primitive_poses:
    - position: {x: 0.87483, y: 0.130382, z: 0.522321}
      orientation: {x: 0.0, y: 0.0, z: 0.088962, w: 0.996035}
is_diff: false
