name: table_pick_0011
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
      dimensions: [0.116041, 0.095025, 0.19405]
    primitive_poses:
    - position: {x: 0.468404, y: 0.120161, z: 0.097025}
      orientation: {x: 0.0, y: 0.0, z: 0.337625, w: 0.941281}
  - header: {frame_id: panda_link0}
    id: box1
    primitives:
    - type: box
      dimensions: [0.076768, 0.077613, 0.098505]
    primitive_poses:
    - position: {x: 0.465873, y: 0.435196, z: 0.049253}
      orientation: {x: 0.0, y: 0.0, z: -0.423683, w: 0.90581}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.075563, 0.119965, 0.077114]
    primitive_poses:
    - position: {x: 0.635141, y: 0.283455, z: 0.038557}
      orientation: {x: 0.0, y: 0.0, z: 0.500828, w: 0.865547}
  - header: {frame_id: panda_link0}
    id: box3
    primitives:
    - type: box
      dimensions: [0.089399, 0.105159, 0.209445]
    primitive_poses:
    - position: {x: 0.593878, y: -0.047753, z: 0.104722}
      orientation: {x: 0.0, y: 0.0, z: -0.41678, w: 0.909008}
is_diff: false
