name: table_under_pick_0013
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
      dimensions: [0.436346, 0.620562, 0.03]
    primitive_poses:
    - position: {x: 0.653219, y: 0.03323, z: 0.360211}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: leg0
    primitives:
    - type: box
      dimensions: [0.04, 0.04, 0.345211]
    primitive_poses:
    - position: {x: 0.455046, y: -0.257051, z: 0.172606}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: leg1
    primitives:
    - type: box
      dimensions: [0.04, 0.04, 0.345211]
    primitive_poses:
    - position: {x: 0.455046, y: 0.32351, z: 0.172606}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: leg2
    primitives:
    - type: box
      dimensions: [0.04, 0.04, 0.345211]
    primitive_poses:
    - position: {x: 0.851392, y: -0.257051, z: 0.172606}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: leg3
    primitives:
    - type: box
      dimensions: [0.04, 0.04, 0.345211]
    primitive_poses:
    - position: {x: 0.851392, y: 0.32351, z: 0.172606}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
