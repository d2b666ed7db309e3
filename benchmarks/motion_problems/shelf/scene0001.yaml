name: shelf_0001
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
      dimensions: [0.3, 0.840272, 0.02]
    primitive_poses:
    - position: {x: 0.692003, y: 0.377584, z: 0.104782}
      orientation: {x: 0.0, y: 0.0, z: 0.193638, w: 0.981073}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.840272, 0.02]
    primitive_poses:
    - position: {x: 0.692003, y: 0.377584, z: 0.390643}
      orientation: {x: 0.0, y: 0.0, z: 0.193638, w: 0.981073}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.840272, 0.02]
    primitive_poses:
    - position: {x: 0.692003, y: 0.377584, z: 0.694283}
      orientation: {x: 0.0, y: 0.0, z: 0.193638, w: 0.981073}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.704283]
    primitive_poses:
    - position: {x: 0.528575, y: 0.775463, z: 0.352142}
      orientation: {x: 0.0, y: 0.0, z: 0.193638, w: 0.981073}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.704283]
    primitive_poses:
    - position: {x: 0.855432, y: -0.020296, z: 0.352142}
      orientation: {x: 0.0, y: 0.0, z: 0.193638, w: 0.981073}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.880272, 0.704283]
    primitive_poses:
    - position: {x: 0.840005, y: 0.438375, z: 0.352142}
      orientation: {x: 0.0, y: 0.0, z: 0.193638, w: 0.981073}
is_diff: false
