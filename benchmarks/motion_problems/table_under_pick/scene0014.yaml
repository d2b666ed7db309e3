name: table_under_pick_0014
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
      dimensions: [0.385066, 0.773329, 0.03]
    primitive_poses:
    - position: {x: 0.609384, y: -0.109195, z: 0.395031}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: leg0
    primitives:
    - type: box
      dimensions: [0.04, 0.04, 0.380031]
    primitive_poses:
    - position: {x: 0.43685, y: -0.475859, z: 0.190015}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: leg1
    primitives:
    - type: box
      dimensions: [0.04, 0.04, 0.380031]
    primitive_poses:
    - position: {x: 0.43685, y: 0.25747, z: 0.190015}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: leg2
    primitives:
    - type: box
      dimensions: [0.04, 0.04, 0.380031]
    primitive_poses:
    - position: {x: 0.781917, y: -0.475859, z: 0.190015}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: leg3
    primitives:
    - type: box
      dimensions: [0.04, 0.04, 0.380031]
    primitive_poses:
    - position: {x: 0.781917, y: 0.25747, z: 0.190015}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
