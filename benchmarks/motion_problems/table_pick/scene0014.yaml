name: table_pick_0014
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
      dimensions: [0.056649, 0.091993, 0.12257]
    primitive_poses:
    - position: {x: 0.57112, y: -0.405364, z: 0.061285}
      orientation: {x: 0.0, y: 0.0, z: 0.858183, w: 0.513344}
  - header: {frame_id: panda_link0}
    id: box1
    primitives:
    - type: box
      dimensions: [0.069339, 0.075954, 0.140788]
    primitive_poses:
    - position: {x: 0.659763, y: -0.174436, z: 0.070394}
      orientation: {x: 0.0, y: 0.0, z: 0.999426, w: 0.033866}
  - header: {frame_id: panda_link0}
    id: cylinder2
    primitives:
    - type: cylinder
      dimensions: [0.233167, 0.034353]
    primitive_poses:
    - position: {x: 0.38229, y: -0.082175, z: 0.116583}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder3
    primitives:
    - type: cylinder
      dimensions: [0.200017, 0.042565]
    primitive_poses:
    - position: {x: 0.652792, y: 0.432967, z: 0.100008}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
