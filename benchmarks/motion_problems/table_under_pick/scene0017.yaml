name: table_under_pick_0017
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
      dimensions: [0.515404, 0.721064, 0.03]
    primitive_poses:
    - position: {x: 0.685208, y: -0.048601, z: 0.39899}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: leg0
    primitives:
    - type: box
      dimensions: [0.04, 0.04, 0.38399]
    primitive_poses:
    - position: {x: 0.447506, y: -0.389133, z: 0.191995}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: leg1
    primitives:
    - type: box
      dimensions: [0.04, 0.04, 0.38399]
    primitive_poses:
    - position: {x: 0.447506, y: 0.291931, z: 0.191995}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: leg2
    primitives:
    - type: box
      dimensions: [0.04, 0.04, 0.38399]
    primitive_poses:
    - position: {x: 0.92291, y: -0.389133, z: 0.191995}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: leg3
    primitives:
    - type: box
      dimensions: [0.04, 0.04, 0.38399]
    primitive_poses:
    - position: {x: 0.92291, y: 0.291931, z: 0.191995}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
