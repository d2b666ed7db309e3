name: shelf_0010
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
      dimensions: [0.3, 0.899013, 0.02]
    primitive_poses:
    - position: {x: 0.718058, y: 0.025638, z: 0.090517}
      orientation: {x: 0.0, y: 0.0, z: -0.028733, w: 0.999587}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.899013, 0.02]
    primitive_poses:
    - position: {x: 0.718058, y: 0.025638, z: 0.378125}
      orientation: {x: 0.0, y: 0.0, z: -0.028733, w: 0.999587}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.899013, 0.02]
    primitive_poses:
    - position: {x: 0.718058, y: 0.025638, z: 0.665505}
      orientation: {x: 0.0, y: 0.0, z: -0.028733, w: 0.999587}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.675505]
    primitive_poses:
    - position: {x: 0.744453, y: 0.484386, z: 0.337753}
      orientation: {x: 0.0, y: 0.0, z: -0.028733, w: 0.999587}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.675505]
    primitive_poses:
    - position: {x: 0.691663, y: -0.433109, z: 0.337753}
      orientation: {x: 0.0, y: 0.0, z: -0.028733, w: 0.999587}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.939013, 0.675505]
    primitive_poses:
    - position: {x: 0.877794, y: 0.016448, z: 0.337753}
      orientation: {x: 0.0, y: 0.0, z: -0.028733, w: 0.999587}
is_diff: false
