name: bookshelf_tall_0021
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
      dimensions: [0.26, 0.500786, 0.012]
    primitive_poses:
    - position: {x: 0.62275, y: 0.226953, z: 0.035544}
      orientation: {x: 0.0, y: 0.0, z: 0.066316, w: 0.997799}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.500786, 0.012]
    primitive_poses:
    - position: {x: 0.62275, y: 0.226953, z: 0.3043}
      orientation: {x: 0.0, y: 0.0, z: 0.066316, w: 0.997799}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.500786, 0.012]
    primitive_poses:
    - position: {x: 0.62275, y: 0.226953, z: 0.564902}
      orientation: {x: 0.0, y: 0.0, z: 0.066316, w: 0.997799}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.500786, 0.012]
    primitive_poses:
    - position: {x: 0.62275, y: 0.226953, z: 0.797814}
      orientation: {x: 0.0, y: 0.0, z: 0.066316, w: 0.997799}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.500786, 0.012]
    primitive_poses:
    - position: {x: 0.62275, y: 0.226953, z: 1.055376}
      orientation: {x: 0.0, y: 0.0, z: 0.066316, w: 0.997799}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.061376]
    primitive_poses:
    - position: {x: 0.588819, y: 0.481091, z: 0.530688}
      orientation: {x: 0.0, y: 0.0, z: 0.066316, w: 0.997799}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.061376]
    primitive_poses:
    - position: {x: 0.656681, y: -0.027184, z: 0.530688}
      orientation: {x: 0.0, y: 0.0, z: 0.066316, w: 0.997799}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.524786, 1.061376]
    primitive_poses:
    - position: {x: 0.757554, y: 0.244952, z: 0.530688}
      orientation: {x: 0.0, y: 0.0, z: 0.066316, w: 0.997799}
is_diff: false
