name: table_pick_0007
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
      dimensions: [0.056881, 0.052696]
    primitive_poses:
    - position: {x: 0.608406, y: -0.27029, z: 0.028441}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box1
    primitives:
    - type: box
      dimensions: [0.101809, 0.100589, 0.101626]
    primitive_poses:
    - position: {x: 0.399482, y: 0.313172, z: 0.050813}
      orientation: {x: 0.0, y: 0.0, z: 0.885169, w: 0.46527}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.119335, 0.113535, 0.114492]
    primitive_poses:
    - position: {x: 0.643721, y: 0.310629, z: 0.057246}
      orientation: {x: 0.0, y: 0.0, z: -0.613301, w: 0.789849}
  - header: {frame_id: panda_link0}
    id: box3
    primitives:
    - type: box
      dimensions: [0.098899, 0.087389, 0.169111]
    primitive_poses:
    - position: {x: 0.428745, y: -0.183881, z: 0.084555}
      orientation: {x: 0.0, y: 0.0, z: -0.795842, w: 0.605505}
is_diff: false
