name: shelf_0009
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
      dimensions: [0.3, 0.739008, 0.02]
    primitive_poses:
    - position: {x: 0.750782, y: 0.140143, z: 0.034665}
      orientation: {x: 0.0, y: 0.0, z: 0.150797, w: 0.988565}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.739008, 0.02]
    primitive_poses:
    - position: {x: 0.750782, y: 0.140143, z: 0.317705}
      orientation: {x: 0.0, y: 0.0, z: 0.150797, w: 0.988565}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.739008, 0.02]
    primitive_poses:
    - position: {x: 0.750782, y: 0.140143, z: 0.640347}
      orientation: {x: 0.0, y: 0.0, z: 0.150797, w: 0.988565}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.650347]
    primitive_poses:
    - position: {x: 0.637635, y: 0.502388, z: 0.325173}
      orientation: {x: 0.0, y: 0.0, z: 0.150797, w: 0.988565}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.650347]
    primitive_poses:
    - position: {x: 0.863929, y: -0.222101, z: 0.325173}
      orientation: {x: 0.0, y: 0.0, z: 0.150797, w: 0.988565}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.779008, 0.650347]
    primitive_poses:
    - position: {x: 0.903505, y: 0.187846, z: 0.325173}
      orientation: {x: 0.0, y: 0.0, z: 0.150797, w: 0.988565}
is_diff: false
