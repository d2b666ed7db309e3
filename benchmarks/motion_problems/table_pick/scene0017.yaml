name: table_pick_0017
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
      dimensions: [0.074174, 0.086149, 0.151466]
    primitive_poses:
    - position: {x: 0.568286, y: -0.177871, z: 0.075733}
      orientation: {x: 0.0, y: 0.0, z: 0.923531, w: 0.383524}
  - header: {frame_id: panda_link0}
    id: box1
    primitives:
    - type: box
      dimensions: [0.075924, 0.040736, 0.234399]
    primitive_poses:
    - position: {x: 0.688872, y: 0.267494, z: 0.117199}
      orientation: {x: 0.0, y: 0.0, z: -0.133628, w: 0.991032}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.064848, 0.074078, 0.240744]
    primitive_poses:
    - position: {x: 0.553638, y: 0.049663, z: 0.120372}
      orientation: {x: 0.0, y: 0.0, z: 0.855974, w: 0.51702}
  - header: {frame_id: panda_link0}
    id: cylinder3
    primitives:
    - type: cylinder
      dimensions: [0.053586, 0.048763]
    primitive_poses:
    - position: {x: 0.39095, y: -0.152003, z: 0.026793}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box4
    primitives:
    - type: box
      dimensions: [0.096138, 0.080994, 0.233625]
    primitive_poses:
    - position: {x: 0.353899, y: 0.255159, z: 0.116813}
      orientation: {x: 0.0, y: 0.0, z: 0.500286, w: 0.86586}
is_diff: false
