name: shelf_0014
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
      dimensions: [0.3, 0.634081, 0.02]
    primitive_poses:
    - position: {x: 0.787016, y: 0.163604, z: 0.091467}
      orientation: {x: 0.0, y: 0.0, z: 0.035216, w: 0.99938}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.634081, 0.02]
    primitive_poses:
    - position: {x: 0.787016, y: 0.163604, z: 0.375713}
      orientation: {x: 0.0, y: 0.0, z: 0.035216, w: 0.99938}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.634081, 0.02]
    primitive_poses:
    - position: {x: 0.787016, y: 0.163604, z: 0.746643}
      orientation: {x: 0.0, y: 0.0, z: 0.035216, w: 0.99938}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.756643]
    primitive_poses:
    - position: {x: 0.763997, y: 0.489833, z: 0.378322}
      orientation: {x: 0.0, y: 0.0, z: 0.035216, w: 0.99938}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.756643]
    primitive_poses:
    - position: {x: 0.810036, y: -0.162626, z: 0.378322}
      orientation: {x: 0.0, y: 0.0, z: 0.035216, w: 0.99938}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.674081, 0.756643]
    primitive_poses:
    - position: {x: 0.94662, y: 0.174866, z: 0.378322}
      orientation: {x: 0.0, y: 0.0, z: 0.035216, w: 0.99938}
is_diff: false
