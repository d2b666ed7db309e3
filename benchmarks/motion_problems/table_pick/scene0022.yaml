name: table_pick_0022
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
      dimensions: [0.06735, 0.083684, 0.056837]
    primitive_poses:
    - position: {x: 0.438784, y: 0.199798, z: 0.028418}
      orientation: {x: 0.0, y: 0.0, z: 0.844856, w: 0.534993}
  - header: {frame_id: panda_link0}
    id: cylinder1
    primitives:
    - type: cylinder
      dimensions: [0.088314, 0.040493]
    primitive_poses:
    - position: {x: 0.732323, y: -0.404627, z: 0.044157}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.057527, 0.042395, 0.210497]
    primitive_poses:
    - position: {x: 0.533625, y: 0.332199, z: 0.105248}
      orientation: {x: 0.0, y: 0.0, z: -0.457411, w: 0.889255}
  - header: {frame_id: panda_link0}
    id: box3
    primitives:
    - type: box
      dimensions: [0.099515, 0.067542, 0.24953]
    primitive_poses:
    - position: {x: 0.478663, y: -0.163129, z: 0.124765}
      orientation: {x: 0.0, y: 0.0, z: -0.128295, w: 0.991736}
  - header: {frame_id: panda_link0}
    id: box4
    primitives:
    - type: box
      dimensions: [0.115496, 0.088149, 0.095101]
    primitive_poses:
    - position: {x: 0.606587, y: 0.009816, z: 0.04755}
      orientation: {x: 0.0, y: 0.0, z: -0.147866, w: 0.989007}
  - header: {frame_id: panda_link0}
    id: box5
    primitives:
    - type: box
      dimensions: [0.041671, 0.045689, 0.214006]
    primitive_poses:
    - position: {x: 0.721151, y: 0.292577, z: 0.107003}
      orientation: {x: 0.0, y: 0.0, z: -0.470118, w: 0.882604}
is_diff: false
