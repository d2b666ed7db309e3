name: table_pick_0032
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
      dimensions: [0.09589, 0.055229, 0.23998]
    primitive_poses:
    - position: {x: 0.439489, y: 0.018647, z: 0.11999}
      orientation: {x: 0.0, y: 0.0, z: -0.742497, w: 0.669849}
  - header: {frame_id: panda_link0}
    id: box1
    primitives:
    - type: box
      dimensions: [0.087762, 0.099704, 0.059246]
    primitive_poses:
    - position: {x: 0.370048, y: 0.260068, z: 0.029623}
      orientation: {x: 0.0, y: 0.0, z: -0.424109, w: 0.905611}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.046069, 0.084006, 0.115183]
    primitive_poses:
    - position: {x: 0.672497, y: -0.340701, z: 0.057592}
      orientation: {x: 0.0, y: 0.0, z: -0.550072, w: 0.835118}
  - header: {frame_id: panda_link0}
    id: box3
    primitives:
    - type: box
      dimensions: [0.088133, 0.073161, 0.237217]
    primitive_poses:
    - position: {x: 0.371536, y: -0.228493, z: 0.118609}
      orientation: {x: 0.0, y: 0.0, z: -0.657981, w: 0.753034}
  - header: {frame_id: panda_link0}
    id: cylinder4
    primitives:
    - type: cylinder
      dimensions: [0.190025, 0.036049]
    primitive_poses:
    - position: {x: 0.501055, y: 0.357825, z: 0.095012}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
