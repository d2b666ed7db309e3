name: table_pick_0003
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
      dimensions: [0.100976, 0.089133, 0.052748]
    primitive_poses:
    - position: {x: 0.579764, y: -0.321298, z: 0.026374}
      orientation: {x: 0.0, y: 0.0, z: -0.524783, w: 0.851236}
  - header: {frame_id: panda_link0}
    id: cylinder1
    primitives:
    - type: cylinder
      dimensions: [0.2499, 0.053225]
    primitive_poses:
    - position: {x: 0.636896, y: -0.013937, z: 0.12495}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.102396, 0.109474, 0.15243]
    primitive_poses:
    - position: {x: 0.429722, y: -0.060962, z: 0.076215}
      orientation: {x: 0.0, y: 0.0, z: -0.546381, w: 0.837537}
  - header: {frame_id: panda_link0}
    id: cylinder3
    primitives:
    - type: cylinder
      dimensions: [0.163638, 0.037914]
    primitive_poses:
    - position: {x: 0.462348, y: 0.207635, z: 0.081819}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder4
    primitives:
    - type: cylinder
      dimensions: [0.065288, 0.026629]
    primitive_poses:
    - position: {x: 0.409926, y: -0.340288, z: 0.032644}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box5
    primitives:
    - type: box
      dimensions: [0.046699, 0.065844, 0.167707]
    primitive_poses:
    - position: {x: 0.644369, y: 0.266012, z: 0.083853}
      orientation: {x: 0.0, y: 0.0, z: 0.974215, w: 0.225621}
is_diff: false
