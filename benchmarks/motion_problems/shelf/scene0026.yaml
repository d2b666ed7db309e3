name: shelf_0026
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
      dimensions: [0.3, 0.674028, 0.02]
    primitive_poses:
    - position: {x: 0.680619, y: 0.381478, z: 0.074872}
      orientation: {x: 0.0, y: 0.0, z: 0.165601, w: 0.986193}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.674028, 0.02]
    primitive_poses:
    - position: {x: 0.680619, y: 0.381478, z: 0.411152}
      orientation: {x: 0.0, y: 0.0, z: 0.165601, w: 0.986193}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.674028, 0.02]
    primitive_poses:
    - position: {x: 0.680619, y: 0.381478, z: 0.726145}
      orientation: {x: 0.0, y: 0.0, z: 0.165601, w: 0.986193}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.736145]
    primitive_poses:
    - position: {x: 0.567274, y: 0.709459, z: 0.368073}
      orientation: {x: 0.0, y: 0.0, z: 0.165601, w: 0.986193}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.736145]
    primitive_poses:
    - position: {x: 0.793964, y: 0.053497, z: 0.368073}
      orientation: {x: 0.0, y: 0.0, z: 0.165601, w: 0.986193}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.714028, 0.736145]
    primitive_poses:
    - position: {x: 0.831844, y: 0.433739, z: 0.368073}
      orientation: {x: 0.0, y: 0.0, z: 0.165601, w: 0.986193}
is_diff: false
