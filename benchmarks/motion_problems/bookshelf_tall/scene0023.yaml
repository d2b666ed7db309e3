name: bookshelf_tall_0023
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
      dimensions: [0.26, 0.463436, 0.012]
    primitive_poses:
    - position: {x: 0.663241, y: -0.273631, z: 0.050769}
      orientation: {x: 0.0, y: 0.0, z: -0.233008, w: 0.972475}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.463436, 0.012]
    primitive_poses:
    - position: {x: 0.663241, y: -0.273631, z: 0.287613}
      orientation: {x: 0.0, y: 0.0, z: -0.233008, w: 0.972475}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.463436, 0.012]
    primitive_poses:
    - position: {x: 0.663241, y: -0.273631, z: 0.51916}
      orientation: {x: 0.0, y: 0.0, z: -0.233008, w: 0.972475}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.463436, 0.012]
    primitive_poses:
    - position: {x: 0.663241, y: -0.273631, z: 0.764866}
      orientation: {x: 0.0, y: 0.0, z: -0.233008, w: 0.972475}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.463436, 0.012]
    primitive_poses:
    - position: {x: 0.663241, y: -0.273631, z: 0.991527}
      orientation: {x: 0.0, y: 0.0, z: -0.233008, w: 0.972475}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.997527]
    primitive_poses:
    - position: {x: 0.770973, y: -0.061725, z: 0.498764}
      orientation: {x: 0.0, y: 0.0, z: -0.233008, w: 0.972475}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.997527]
    primitive_poses:
    - position: {x: 0.55551, y: -0.485536, z: 0.498764}
      orientation: {x: 0.0, y: 0.0, z: -0.233008, w: 0.972475}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.487436, 0.997527]
    primitive_poses:
    - position: {x: 0.784474, y: -0.335264, z: 0.498764}
      orientation: {x: 0.0, y: 0.0, z: -0.233008, w: 0.972475}
is_diff: false
