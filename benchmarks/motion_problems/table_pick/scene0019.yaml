name: table_pick_0019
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
      dimensions: [0.178338, 0.05707]
    primitive_poses:
    - position: {x: 0.511431, y: 0.113631, z: 0.089169}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder1
    primitives:
    - type: cylinder
      dimensions: [0.155074, 0.031685]
    primitive_poses:
    - position: {x: 0.564888, y: -0.264541, z: 0.077537}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder2
    primitives:
    - type: cylinder
      dimensions: [0.162699, 0.047366]
    primitive_poses:
    - position: {x: 0.635133, y: 0.408162, z: 0.08135}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box3
    primitives:
    - type: box
      dimensions: [0.053584, 0.059766, 0.102567]
    primitive_poses:
    - position: {x: 0.427926, y: 0.285871, z: 0.051283}
      orientation: {x: 0.0, y: 0.0, z: -0.884959, w: 0.465668}
  - header: {frame_id: panda_link0}
    id: cylinder4
    primitives:
    - type: cylinder
      dimensions: [0.201565, 0.033466]
    primitive_poses:
    - position: {x: 0.662976, y: -0.07939, z: 0.100782}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder5
    primitives:
    - type: cylinder
      dimensions: [0.173504, 0.022069]
    primitive_poses:
    - position: {x: 0.657215, y: -0.423174, z: 0.086752}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
