name: shelf_0021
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
      dimensions: [0.3, 0.6185, 0.02]
    primitive_poses:
    - position: {x: 0.745078, y: -0.1435, z: 0.036235}
      orientation: {x: 0.0, y: 0.0, z: -0.082695, w: 0.996575}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.6185, 0.02]
    primitive_poses:
    - position: {x: 0.745078, y: -0.1435, z: 0.341753}
      orientation: {x: 0.0, y: 0.0, z: -0.082695, w: 0.996575}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.6185, 0.02]
    primitive_poses:
    - position: {x: 0.745078, y: -0.1435, z: 0.677454}
      orientation: {x: 0.0, y: 0.0, z: -0.082695, w: 0.996575}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.687454]
    primitive_poses:
    - position: {x: 0.797697, y: 0.171383, z: 0.343727}
      orientation: {x: 0.0, y: 0.0, z: -0.082695, w: 0.996575}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.687454]
    primitive_poses:
    - position: {x: 0.692458, y: -0.458384, z: 0.343727}
      orientation: {x: 0.0, y: 0.0, z: -0.082695, w: 0.996575}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.6585, 0.687454]
    primitive_poses:
    - position: {x: 0.902889, y: -0.169872, z: 0.343727}
      orientation: {x: 0.0, y: 0.0, z: -0.082695, w: 0.996575}
is_diff: false
