name: table_under_pick_0021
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
    id: raised_top
    primitives:
    - type: box
      dimensions: [0.382417, 0.836117, 0.03]
    primitive_poses:
    - position: {x: 0.664426, y: -0.077448, z: 0.333461}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: leg0
    primitives:
    - type: box
      dimensions: [0.04, 0.04, 0.318461]
    primitive_poses:
    - position: {x: 0.493217, y: -0.475507, z: 0.15923}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: leg1
    primitives:
    - type: box
      dimensions: [0.04, 0.04, 0.318461]
    primitive_poses:
    - position: {x: 0.493217, y: 0.320611, z: 0.15923}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: leg2
    primitives:
    - type: box
      dimensions: [0.04, 0.04, 0.318461]
    primitive_poses:
    - position: {x: 0.835635, y: -0.475507, z: 0.15923}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: leg3
    primitives:
    - type: box
      dimensions: [0.04, 0.04, 0.318461]
    primitive_poses:
    - position: {x: 0.835635, y: 0.320611, z: 0.15923}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
