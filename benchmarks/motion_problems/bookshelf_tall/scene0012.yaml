name: bookshelf_tall_0012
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
      dimensions: [0.26, 0.450659, 0.012]
    primitive_poses:
    - position: {x: 0.640311, y: 0.200619, z: 0.045026}
      orientation: {x: 0.0, y: 0.0, z: 0.231793, w: 0.972765}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.450659, 0.012]
    primitive_poses:
    - position: {x: 0.640311, y: 0.200619, z: 0.285775}
      orientation: {x: 0.0, y: 0.0, z: 0.231793, w: 0.972765}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.450659, 0.012]
    primitive_poses:
    - position: {x: 0.640311, y: 0.200619, z: 0.51557}
      orientation: {x: 0.0, y: 0.0, z: 0.231793, w: 0.972765}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.450659, 0.012]
    primitive_poses:
    - position: {x: 0.640311, y: 0.200619, z: 0.780284}
      orientation: {x: 0.0, y: 0.0, z: 0.231793, w: 0.972765}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.450659, 0.012]
    primitive_poses:
    - position: {x: 0.640311, y: 0.200619, z: 1.014948}
      orientation: {x: 0.0, y: 0.0, z: 0.231793, w: 0.972765}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.020948]
    primitive_poses:
    - position: {x: 0.535991, y: 0.407091, z: 0.510474}
      orientation: {x: 0.0, y: 0.0, z: 0.231793, w: 0.972765}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.020948]
    primitive_poses:
    - position: {x: 0.744632, y: -0.005852, z: 0.510474}
      orientation: {x: 0.0, y: 0.0, z: 0.231793, w: 0.972765}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.474659, 1.020948]
    primitive_poses:
    - position: {x: 0.761697, y: 0.26195, z: 0.510474}
      orientation: {x: 0.0, y: 0.0, z: 0.231793, w: 0.972765}
  - header: {frame_id: panda_link0}
    id: divider
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.229795]
    primitive_poses:
    - position: {x: 0.668487, y: 0.144853, z: 0.406673}
      orientation: {x: 0.0, y: 0.0, z: 0.231793, w: 0.972765}
is_diff: false
