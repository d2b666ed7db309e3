name: shelf_0005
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
      dimensions: [0.3, 0.628384, 0.02]
    primitive_poses:
    - position: {x: 0.650426, y: -0.265903, z: 0.089609}
      orientation: {x: 0.0, y: 0.0, z: -0.211818, w: 0.977309}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.628384, 0.02]
    primitive_poses:
    - position: {x: 0.650426, y: -0.265903, z: 0.411154}
      orientation: {x: 0.0, y: 0.0, z: -0.211818, w: 0.977309}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.628384, 0.02]
    primitive_poses:
    - position: {x: 0.650426, y: -0.265903, z: 0.69892}
      orientation: {x: 0.0, y: 0.0, z: -0.211818, w: 0.977309}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.70892]
    primitive_poses:
    - position: {x: 0.784648, y: 0.029199, z: 0.35446}
      orientation: {x: 0.0, y: 0.0, z: -0.211818, w: 0.977309}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.70892]
    primitive_poses:
    - position: {x: 0.516203, y: -0.561004, z: 0.35446}
      orientation: {x: 0.0, y: 0.0, z: -0.211818, w: 0.977309}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.668384, 0.70892]
    primitive_poses:
    - position: {x: 0.796068, y: -0.332146, z: 0.35446}
      orientation: {x: 0.0, y: 0.0, z: -0.211818, w: 0.977309}
is_diff: false
