name: table_pick_0001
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
      dimensions: [0.053306, 0.05651]
    primitive_poses:
    - position: {x: 0.457915, y: -0.413124, z: 0.026653}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder1
    primitives:
    - type: cylinder
      dimensions: [0.158725, 0.052634]
    primitive_poses:
    - position: {x: 0.592654, y: 0.206547, z: 0.079362}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder2
    primitives:
    - type: cylinder
      dimensions: [0.056717, 0.027026]
    primitive_poses:
    - position: {x: 0.351095, y: 0.321664, z: 0.028359}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box3
    primitives:
    - type: box
      dimensions: [0.042266, 0.049943, 0.109942]
    primitive_poses:
    - position: {x: 0.695272, y: 0.037315, z: 0.054971}
      orientation: {x: 0.0, y: 0.0, z: 0.510729, w: 0.859742}
  - header: {frame_id: panda_link0}
    id: cylinder4
    primitives:
    - type: cylinder
      dimensions: [0.246167, 0.046018]
    primitive_poses:
    - position: {x: 0.503471, y: 0.447489, z: 0.123084}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder5
    primitives:
    - type: cylinder
      dimensions: [0.147167, 0.057362]
    primitive_poses:
    - position: {x: 0.560142, y: -0.170782, z: 0.073584}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
