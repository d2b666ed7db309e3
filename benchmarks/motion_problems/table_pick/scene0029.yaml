name: table_pick_0029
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
      dimensions: [0.058565, 0.051286, 0.242093]
    primitive_poses:
    - position: {x: 0.634243, y: -0.308966, z: 0.121046}
      orientation: {x: 0.0, y: 0.0, z: -0.184533, w: 0.982826}
  - header: {frame_id: panda_link0}
    id: box1
    primitives:
    - type: box
      dimensions: [0.112028, 0.049865, 0.12883]
    primitive_poses:
    - position: {x: 0.389215, y: -0.331221, z: 0.064415}
      orientation: {x: 0.0, y: 0.0, z: -0.58098, w: 0.813918}
  - header: {frame_id: panda_link0}
    id: cylinder2
    primitives:
    - type: cylinder
      dimensions: [0.141867, 0.040704]
    primitive_poses:
    - position: {x: 0.713765, y: -0.09266, z: 0.070933}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder3
    primitives:
    - type: cylinder
      dimensions: [0.082446, 0.034768]
    primitive_poses:
    - position: {x: 0.451509, y: 0.222033, z: 0.041223}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
