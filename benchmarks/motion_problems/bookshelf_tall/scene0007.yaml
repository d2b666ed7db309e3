name: bookshelf_tall_0007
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
      dimensions: [0.26, 0.45411, 0.012]
    primitive_poses:
    - position: {x: 0.625973, y: -0.323367, z: 0.026664}
      orientation: {x: 0.0, y: 0.0, z: -0.147156, w: 0.989113}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.45411, 0.012]
    primitive_poses:
    - position: {x: 0.625973, y: -0.323367, z: 0.246978}
      orientation: {x: 0.0, y: 0.0, z: -0.147156, w: 0.989113}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.45411, 0.012]
    primitive_poses:
    - position: {x: 0.625973, y: -0.323367, z: 0.500524}
      orientation: {x: 0.0, y: 0.0, z: -0.147156, w: 0.989113}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.45411, 0.012]
    primitive_poses:
    - position: {x: 0.625973, y: -0.323367, z: 0.770563}
      orientation: {x: 0.0, y: 0.0, z: -0.147156, w: 0.989113}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.45411, 0.012]
    primitive_poses:
    - position: {x: 0.625973, y: -0.323367, z: 1.011859}
      orientation: {x: 0.0, y: 0.0, z: -0.147156, w: 0.989113}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.017859]
    primitive_poses:
    - position: {x: 0.693816, y: -0.100406, z: 0.50893}
      orientation: {x: 0.0, y: 0.0, z: -0.147156, w: 0.989113}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.017859]
    primitive_poses:
    - position: {x: 0.558129, y: -0.546328, z: 0.50893}
      orientation: {x: 0.0, y: 0.0, z: -0.147156, w: 0.989113}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.47811, 1.017859]
    primitive_poses:
    - position: {x: 0.756082, y: -0.362958, z: 0.50893}
      orientation: {x: 0.0, y: 0.0, z: -0.147156, w: 0.989113}
is_diff: false
