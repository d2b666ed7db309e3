name: table_pick_0009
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
      dimensions: [0.075037, 0.058388, 0.146417]
    primitive_poses:
    - position: {x: 0.403786, y: -0.44524, z: 0.073209}
      orientation: {x: 0.0, y: 0.0, z: 0.613606, w: 0.789612}
  - header: {frame_id: panda_link0}
    id: cylinder1
    primitives:
    - type: cylinder
      dimensions: [0.235182, 0.023071]
    primitive_poses:
    - position: {x: 0.690664, y: -0.041482, z: 0.117591}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.092384, 0.064469, 0.154248]
    primitive_poses:
    - position: {x: 0.601306, y: -0.292073, z: 0.077124}
      orientation: {x: 0.0, y: 0.0, z: 0.99995, w: 0.009981}
  - header: {frame_id: panda_link0}
    id: box3
    primitives:
    - type: box
      dimensions: [0.108829, 0.080102, 0.086714]
    primitive_poses:
    - position: {x: 0.393557, y: 0.057606, z: 0.043357}
      orientation: {x: 0.0, y: 0.0, z: -0.961155, w: 0.276008}
is_diff: false
