name: shelf_0029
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
      dimensions: [0.3, 0.621947, 0.02]
    primitive_poses:
    - position: {x: 0.73022, y: 0.144939, z: 0.058102}
      orientation: {x: 0.0, y: 0.0, z: 0.025338, w: 0.999679}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.621947, 0.02]
    primitive_poses:
    - position: {x: 0.73022, y: 0.144939, z: 0.427994}
      orientation: {x: 0.0, y: 0.0, z: 0.025338, w: 0.999679}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.621947, 0.02]
    primitive_poses:
    - position: {x: 0.73022, y: 0.144939, z: 0.750878}
      orientation: {x: 0.0, y: 0.0, z: 0.025338, w: 0.999679}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.760878]
    primitive_poses:
    - position: {x: 0.713959, y: 0.4655, z: 0.380439}
      orientation: {x: 0.0, y: 0.0, z: 0.025338, w: 0.999679}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.760878]
    primitive_poses:
    - position: {x: 0.746481, y: -0.175622, z: 0.380439}
      orientation: {x: 0.0, y: 0.0, z: 0.025338, w: 0.999679}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.661947, 0.760878]
    primitive_poses:
    - position: {x: 0.890015, y: 0.153045, z: 0.380439}
      orientation: {x: 0.0, y: 0.0, z: 0.025338, w: 0.999679}
is_diff: false
