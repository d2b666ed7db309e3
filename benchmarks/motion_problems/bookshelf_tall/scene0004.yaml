name: bookshelf_tall_0004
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
      dimensions: [0.26, 0.562334, 0.012]
    primitive_poses:
    - position: {x: 0.681983, y: 0.160448, z: 0.012498}
      orientation: {x: 0.0, y: 0.0, z: 0.136636, w: 0.990621}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.562334, 0.012]
    primitive_poses:
    - position: {x: 0.681983, y: 0.160448, z: 0.259855}
      orientation: {x: 0.0, y: 0.0, z: 0.136636, w: 0.990621}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.562334, 0.012]
    primitive_poses:
    - position: {x: 0.681983, y: 0.160448, z: 0.502545}
      orientation: {x: 0.0, y: 0.0, z: 0.136636, w: 0.990621}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.562334, 0.012]
    primitive_poses:
    - position: {x: 0.681983, y: 0.160448, z: 0.756986}
      orientation: {x: 0.0, y: 0.0, z: 0.136636, w: 0.990621}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.562334, 0.012]
    primitive_poses:
    - position: {x: 0.681983, y: 0.160448, z: 0.989802}
      orientation: {x: 0.0, y: 0.0, z: 0.136636, w: 0.990621}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.995802]
    primitive_poses:
    - position: {x: 0.604244, y: 0.436893, z: 0.497901}
      orientation: {x: 0.0, y: 0.0, z: 0.136636, w: 0.990621}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.995802]
    primitive_poses:
    - position: {x: 0.759721, y: -0.115996, z: 0.497901}
      orientation: {x: 0.0, y: 0.0, z: 0.136636, w: 0.990621}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.586334, 0.995802]
    primitive_poses:
    - position: {x: 0.812904, y: 0.197265, z: 0.497901}
      orientation: {x: 0.0, y: 0.0, z: 0.136636, w: 0.990621}
is_diff: false
