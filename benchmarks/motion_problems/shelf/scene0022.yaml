name: shelf_0022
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
      dimensions: [0.3, 0.660816, 0.02]
    primitive_poses:
    - position: {x: 0.774448, y: -0.132895, z: 0.070866}
      orientation: {x: 0.0, y: 0.0, z: -0.060505, w: 0.998168}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.660816, 0.02]
    primitive_poses:
    - position: {x: 0.774448, y: -0.132895, z: 0.375704}
      orientation: {x: 0.0, y: 0.0, z: -0.060505, w: 0.998168}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.660816, 0.02]
    primitive_poses:
    - position: {x: 0.774448, y: -0.132895, z: 0.711278}
      orientation: {x: 0.0, y: 0.0, z: -0.060505, w: 0.998168}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.721278]
    primitive_poses:
    - position: {x: 0.815565, y: 0.205021, z: 0.360639}
      orientation: {x: 0.0, y: 0.0, z: -0.060505, w: 0.998168}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.721278]
    primitive_poses:
    - position: {x: 0.733331, y: -0.470811, z: 0.360639}
      orientation: {x: 0.0, y: 0.0, z: -0.060505, w: 0.998168}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.700816, 0.721278]
    primitive_poses:
    - position: {x: 0.933277, y: -0.152221, z: 0.360639}
      orientation: {x: 0.0, y: 0.0, z: -0.060505, w: 0.998168}
is_diff: false
