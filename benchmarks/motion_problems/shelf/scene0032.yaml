name: shelf_0032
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
      dimensions: [0.3, 0.654001, 0.02]
    primitive_poses:
    - position: {x: 0.807255, y: 0.201048, z: -0.000707}
      orientation: {x: 0.0, y: 0.0, z: 0.071472, w: 0.997443}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.654001, 0.02]
    primitive_poses:
    - position: {x: 0.807255, y: 0.201048, z: 0.315007}
      orientation: {x: 0.0, y: 0.0, z: 0.071472, w: 0.997443}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.654001, 0.02]
    primitive_poses:
    - position: {x: 0.807255, y: 0.201048, z: 0.672576}
      orientation: {x: 0.0, y: 0.0, z: 0.071472, w: 0.997443}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.682576]
    primitive_poses:
    - position: {x: 0.759206, y: 0.534606, z: 0.341288}
      orientation: {x: 0.0, y: 0.0, z: 0.071472, w: 0.997443}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.682576]
    primitive_poses:
    - position: {x: 0.855305, y: -0.13251, z: 0.341288}
      orientation: {x: 0.0, y: 0.0, z: 0.071472, w: 0.997443}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.694001, 0.682576]
    primitive_poses:
    - position: {x: 0.965621, y: 0.223861, z: 0.341288}
      orientation: {x: 0.0, y: 0.0, z: 0.071472, w: 0.997443}
is_diff: false
