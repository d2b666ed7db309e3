name: shelf_0008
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
      dimensions: [0.3, 0.835482, 0.02]
    primitive_poses:
    - position: {x: 0.667769, y: -0.223586, z: 0.106408}
      orientation: {x: 0.0, y: 0.0, z: -0.191962, w: 0.981402}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.835482, 0.02]
    primitive_poses:
    - position: {x: 0.667769, y: -0.223586, z: 0.484798}
      orientation: {x: 0.0, y: 0.0, z: -0.191962, w: 0.981402}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.835482, 0.02]
    primitive_poses:
    - position: {x: 0.667769, y: -0.223586, z: 0.793546}
      orientation: {x: 0.0, y: 0.0, z: -0.191962, w: 0.981402}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.803546]
    primitive_poses:
    - position: {x: 0.828935, y: 0.172631, z: 0.401773}
      orientation: {x: 0.0, y: 0.0, z: -0.191962, w: 0.981402}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.803546]
    primitive_poses:
    - position: {x: 0.506604, y: -0.619803, z: 0.401773}
      orientation: {x: 0.0, y: 0.0, z: -0.191962, w: 0.981402}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.875482, 0.803546]
    primitive_poses:
    - position: {x: 0.815978, y: -0.283871, z: 0.401773}
      orientation: {x: 0.0, y: 0.0, z: -0.191962, w: 0.981402}
is_diff: false
