name: table_pick_0040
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
    id: cylinder0
    primitives:
    - type: cylinder
      dimensions: [0.06646, 0.057757]
    primitive_poses:
    - position: {x: 0.424691, y: -0.030265, z: 0.03323}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder1
    primitives:
    - type: cylinder
      dimensions: [0.244289, 0.056038]
    primitive_poses:
    - position: {x: 0.461624, y: -0.313528, z: 0.122145}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder2
    primitives:
    - type: cylinder
      dimensions: [0.159289, 0.022516]
    primitive_poses:
    - position: {x: 0.49782, y: 0.247036, z: 0.079644}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box3
    primitives:
    - type: box
      dimensions: [0.100155, 0.110063, 0.065869]
    primitive_poses:
    - position: {x: 0.621656, y: -0.332556, z: 0.032934}
      orientation: {x: 0.0, y: 0.0, z: -0.978273, w: 0.20732}
  - header: {frame_id: panda_link0}
    id: box4
    primitives:
    - type: box
      dimensions: [0.07738, 0.059652, 0.249351]
    primitive_poses:
    - position: {x: 0.663262, y: -0.01141, z: 0.124675}
      orientation: {x: 0.0, y: 0.0, z: -0.587177, w: 0.809459}
is_diff: false
