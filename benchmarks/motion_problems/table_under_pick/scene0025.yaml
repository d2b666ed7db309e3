name: table_under_pick_0025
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
      dimensions: [0.415322, 0.652193, 0.03]
    primitive_poses:
    - position: {x: 0.705007, y: -0.030042, z: 0.350332}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: leg0
    primitives:
    - type: box
      dimensions: [0.04, 0.04, 0.335332]
    primitive_poses:
    - position: {x: 0.517346, y: -0.336138, z: 0.167666}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: leg1
    primitives:
    - type: box
      dimensions: [0.04, 0.04, 0.335332]
    primitive_poses:
    - position: {x: 0.517346, y: 0.276055, z: 0.167666}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: leg2
    primitives:
    - type: box
      dimensions: [0.04, 0.04, 0.335332]
    primitive_poses:
    - position: {x: 0.892668, y: -0.336138, z: 0.167666}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: leg3
    primitives:
    - type: box
      dimensions: [0.04, 0.04, 0.335332]
    primitive_poses:
    - position: {x: 0.892668, y: 0.276055, z: 0.167666}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
