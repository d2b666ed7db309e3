name: bookshelf_tall_0016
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
      dimensions: [0.26, 0.621089, 0.012]
    primitive_poses:
    - position: {x: 0.667292, y: 0.211813, z: 0.010809}
      orientation: {x: 0.0, y: 0.0, z: 0.206399, w: 0.978468}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.621089, 0.012]
    primitive_poses:
    - position: {x: 0.667292, y: 0.211813, z: 0.282612}
      orientation: {x: 0.0, y: 0.0, z: 0.206399, w: 0.978468}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.621089, 0.012]
    primitive_poses:
    - position: {x: 0.667292, y: 0.211813, z: 0.511251}
      orientation: {x: 0.0, y: 0.0, z: 0.206399, w: 0.978468}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.621089, 0.012]
    primitive_poses:
    - position: {x: 0.667292, y: 0.211813, z: 0.786954}
      orientation: {x: 0.0, y: 0.0, z: 0.206399, w: 0.978468}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.621089, 0.012]
    primitive_poses:
    - position: {x: 0.667292, y: 0.211813, z: 1.03692}
      orientation: {x: 0.0, y: 0.0, z: 0.206399, w: 0.978468}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.04292]
    primitive_poses:
    - position: {x: 0.539437, y: 0.501387, z: 0.52146}
      orientation: {x: 0.0, y: 0.0, z: 0.206399, w: 0.978468}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.04292]
    primitive_poses:
    - position: {x: 0.795148, y: -0.077761, z: 0.52146}
      orientation: {x: 0.0, y: 0.0, z: 0.206399, w: 0.978468}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.645089, 1.04292]
    primitive_poses:
    - position: {x: 0.791705, y: 0.266745, z: 0.52146}
      orientation: {x: 0.0, y: 0.0, z: 0.206399, w: 0.978468}
  - header: {frame_id: panda_link0}
    id: divider
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.275704]
    primitive_poses:
    - position: {x: 0.633834, y: 0.287591, z: 0.655103}
      orientation: {x: 0.0, y: 0.0, z: 0.206399, w: 0.978468}
is_diff: false
