name: bookshelf_tall_0018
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
      dimensions: [0.26, 0.647233, 0.012]
    primitive_poses:
    - position: {x: 0.733467, y: 0.066032, z: 0.011278}
      orientation: {x: 0.0, y: 0.0, z: -0.024093, w: 0.99971}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.647233, 0.012]
    primitive_poses:
    - position: {x: 0.733467, y: 0.066032, z: 0.255753}
      orientation: {x: 0.0, y: 0.0, z: -0.024093, w: 0.99971}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.647233, 0.012]
    primitive_poses:
    - position: {x: 0.733467, y: 0.066032, z: 0.510999}
      orientation: {x: 0.0, y: 0.0, z: -0.024093, w: 0.99971}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.647233, 0.012]
    primitive_poses:
    - position: {x: 0.733467, y: 0.066032, z: 0.752959}
      orientation: {x: 0.0, y: 0.0, z: -0.024093, w: 0.99971}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.647233, 0.012]
    primitive_poses:
    - position: {x: 0.733467, y: 0.066032, z: 1.02516}
      orientation: {x: 0.0, y: 0.0, z: -0.024093, w: 0.99971}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.03116]
    primitive_poses:
    - position: {x: 0.749345, y: 0.395265, z: 0.51558}
      orientation: {x: 0.0, y: 0.0, z: -0.024093, w: 0.99971}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.03116]
    primitive_poses:
    - position: {x: 0.717588, y: -0.263202, z: 0.51558}
      orientation: {x: 0.0, y: 0.0, z: -0.024093, w: 0.99971}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.671233, 1.03116]
    primitive_poses:
    - position: {x: 0.869309, y: 0.05948, z: 0.51558}
      orientation: {x: 0.0, y: 0.0, z: -0.024093, w: 0.99971}
is_diff: false
