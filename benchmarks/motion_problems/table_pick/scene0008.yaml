name: table_pick_0008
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
      dimensions: [0.082372, 0.092106, 0.189053]
    primitive_poses:
    - position: {x: 0.473007, y: -0.113286, z: 0.094527}
      orientation: {x: 0.0, y: 0.0, z: 0.781873, w: 0.623438}
  - header: {frame_id: panda_link0}
    id: cylinder1
    primitives:
    - type: cylinder
      dimensions: [0.09741, 0.055107]
    primitive_poses:
    - position: {x: 0.467415, y: -0.399286, z: 0.048705}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.066472, 0.067793, 0.056354]
    primitive_poses:
    - position: {x: 0.613018, y: 0.096551, z: 0.028177}
      orientation: {x: 0.0, y: 0.0, z: 0.991872, w: 0.12724}
  - header: {frame_id: panda_link0}
    id: box3
    primitives:
    - type: box
      dimensions: [0.106776, 0.065903, 0.189018]
    primitive_poses:
    - position: {x: 0.457843, y: 0.185239, z: 0.094509}
      orientation: {x: 0.0, y: 0.0, z: 0.377435, w: 0.926036}
  - header: {frame_id: panda_link0}
    id: box4
    primitives:
    - type: box
      dimensions: [0.061597, 0.043394, 0.146181]
    primitive_poses:
    - position: {x: 0.740423, y: 0.255286, z: 0.073091}
      orientation: {x: 0.0, y: 0.0, z: 0.253497, w: 0.967336}
is_diff: false
