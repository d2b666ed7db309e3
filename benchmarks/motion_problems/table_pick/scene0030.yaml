name: table_pick_0030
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
      dimensions: [0.238172, 0.054076]
    primitive_poses:
    - position: {x: 0.407748, y: 0.051173, z: 0.119086}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder1
    primitives:
    - type: cylinder
      dimensions: [0.212176, 0.026561]
    primitive_poses:
    - position: {x: 0.625296, y: 0.361807, z: 0.106088}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder2
    primitives:
    - type: cylinder
      dimensions: [0.119109, 0.041014]
    primitive_poses:
    - position: {x: 0.558385, y: -0.167536, z: 0.059555}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder3
    primitives:
    - type: cylinder
      dimensions: [0.10937, 0.027452]
    primitive_poses:
    - position: {x: 0.354528, y: -0.137057, z: 0.054685}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder4
    primitives:
    - type: cylinder
      dimensions: [0.1468, 0.046875]
    primitive_poses:
    - position: {x: 0.434281, y: 0.336997, z: 0.0734}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
