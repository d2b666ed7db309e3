name: shelf_0033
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
      dimensions: [0.3, 0.839121, 0.02]
    primitive_poses:
    - position: {x: 0.838455, y: -0.102477, z: 0.043789}
      orientation: {x: 0.0, y: 0.0, z: -0.077049, w: 0.997027}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.839121, 0.02]
    primitive_poses:
    - position: {x: 0.838455, y: -0.102477, z: 0.380838}
      orientation: {x: 0.0, y: 0.0, z: -0.077049, w: 0.997027}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.839121, 0.02]
    primitive_poses:
    - position: {x: 0.838455, y: -0.102477, z: 0.737496}
      orientation: {x: 0.0, y: 0.0, z: -0.077049, w: 0.997027}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.747496]
    primitive_poses:
    - position: {x: 0.904453, y: 0.321983, z: 0.373748}
      orientation: {x: 0.0, y: 0.0, z: -0.077049, w: 0.997027}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.747496]
    primitive_poses:
    - position: {x: 0.772457, y: -0.526938, z: 0.373748}
      orientation: {x: 0.0, y: 0.0, z: -0.077049, w: 0.997027}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.879121, 0.747496]
    primitive_poses:
    - position: {x: 0.996555, y: -0.12706, z: 0.373748}
      orientation: {x: 0.0, y: 0.0, z: -0.077049, w: 0.997027}
is_diff: false
