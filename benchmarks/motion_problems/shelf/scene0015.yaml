name: shelf_0015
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
      dimensions: [0.3, 0.837196, 0.02]
    primitive_poses:
    - position: {x: 0.70137, y: 0.146672, z: -0.008917}
      orientation: {x: 0.0, y: 0.0, z: 0.200803, w: 0.979632}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.837196, 0.02]
    primitive_poses:
    - position: {x: 0.70137, y: 0.146672, z: 0.348272}
      orientation: {x: 0.0, y: 0.0, z: 0.200803, w: 0.979632}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.837196, 0.02]
    primitive_poses:
    - position: {x: 0.70137, y: 0.146672, z: 0.653567}
      orientation: {x: 0.0, y: 0.0, z: 0.200803, w: 0.979632}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.663567]
    primitive_poses:
    - position: {x: 0.532749, y: 0.540707, z: 0.331783}
      orientation: {x: 0.0, y: 0.0, z: 0.200803, w: 0.979632}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.663567]
    primitive_poses:
    - position: {x: 0.869991, y: -0.247362, z: 0.331783}
      orientation: {x: 0.0, y: 0.0, z: 0.200803, w: 0.979632}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.877196, 0.663567]
    primitive_poses:
    - position: {x: 0.848467, y: 0.209621, z: 0.331783}
      orientation: {x: 0.0, y: 0.0, z: 0.200803, w: 0.979632}
is_diff: false
