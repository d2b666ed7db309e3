name: table_pick_0038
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
    id: box0
    primitives:
    - type: box
      dimensions: [0.065446, 0.057323, 0.171061]
    primitive_poses:
    - position: {x: 0.709954, y: -0.28256, z: 0.08553}
      orientation: {x: 0.0, y: 0.0, z: 0.892688, w: 0.450675}
  - header: {frame_id: panda_link0}
    id: box1
    primitives:
    - type: box
      dimensions: [0.089003, 0.047373, 0.155154]
    primitive_poses:
    - position: {x: 0.528932, y: 0.210135, z: 0.077577}
      orientation: {x: 0.0, y: 0.0, z: 0.926999, w: 0.375064}
  - header: {frame_id: panda_link0}
    id: cylinder2
    primitives:
    - type: cylinder
      dimensions: [0.139924, 0.031907]
    primitive_poses:
    - position: {x: 0.398091, y: 0.417126, z: 0.069962}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
