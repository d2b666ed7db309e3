name: bookshelf_tall_0010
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
      dimensions: [0.26, 0.621882, 0.012]
    primitive_poses:
    - position: {x: 0.616762, y: 0.322779, z: 0.006593}
      orientation: {x: 0.0, y: 0.0, z: 0.116724, w: 0.993164}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.621882, 0.012]
    primitive_poses:
    - position: {x: 0.616762, y: 0.322779, z: 0.266291}
      orientation: {x: 0.0, y: 0.0, z: 0.116724, w: 0.993164}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.621882, 0.012]
    primitive_poses:
    - position: {x: 0.616762, y: 0.322779, z: 0.498825}
      orientation: {x: 0.0, y: 0.0, z: 0.116724, w: 0.993164}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.621882, 0.012]
    primitive_poses:
    - position: {x: 0.616762, y: 0.322779, z: 0.744692}
      orientation: {x: 0.0, y: 0.0, z: 0.116724, w: 0.993164}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.621882, 0.012]
    primitive_poses:
    - position: {x: 0.616762, y: 0.322779, z: 0.976385}
      orientation: {x: 0.0, y: 0.0, z: 0.116724, w: 0.993164}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.982385]
    primitive_poses:
    - position: {x: 0.543278, y: 0.631084, z: 0.491192}
      orientation: {x: 0.0, y: 0.0, z: 0.116724, w: 0.993164}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.982385]
    primitive_poses:
    - position: {x: 0.690245, y: 0.014474, z: 0.491192}
      orientation: {x: 0.0, y: 0.0, z: 0.116724, w: 0.993164}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.645882, 0.982385]
    primitive_poses:
    - position: {x: 0.749056, y: 0.354311, z: 0.491192}
      orientation: {x: 0.0, y: 0.0, z: 0.116724, w: 0.993164}
  - header: {frame_id: panda_link0}
    id: divider
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.231693]
    primitive_poses:
    - position: {x: 0.625712, y: 0.285227, z: 0.866538}
      orientation: {x: 0.0, y: 0.0, z: 0.116724, w: 0.993164}
is_diff: false
