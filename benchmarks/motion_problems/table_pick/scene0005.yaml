name: table_pick_0005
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
      dimensions: [0.108119, 0.111124, 0.214493]
    primitive_poses:
    - position: {x: 0.54768, y: -0.02478, z: 0.107247}
      orientation: {x: 0.0, y: 0.0, z: -0.971988, w: 0.235031}
  - header: {frame_id: panda_link0}
    id: cylinder1
    primitives:
    - type: cylinder
      dimensions: [0.130149, 0.022856]
    primitive_poses:
    - position: {x: 0.353756, y: -0.186522, z: 0.065074}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.045289, 0.042225, 0.240027]
    primitive_poses:
    - position: {x: 0.734905, y: -0.037025, z: 0.120014}
      orientation: {x: 0.0, y: 0.0, z: 0.498034, w: 0.867157}
  - header: {frame_id: panda_link0}
    id: box3
    primitives:
    - type: box
      dimensions: [0.046996, 0.098973, 0.14518]
    primitive_poses:
    - position: {x: 0.448271, y: 0.202868, z: 0.07259}
      orientation: {x: 0.0, y: 0.0, z: 0.905378, w: 0.424607}
  - header: {frame_id: panda_link0}
    id: box4
    primitives:
    - type: box
      dimensions: [0.118621, 0.074298, 0.201188]
    primitive_poses:
    - position: {x: 0.610079, y: -0.203214, z: 0.100594}
      orientation: {x: 0.0, y: 0.0, z: 0.872029, w: 0.489453}
is_diff: false
