name: table_pick_0039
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
      dimensions: [0.208383, 0.046972]
    primitive_poses:
    - position: {x: 0.472336, y: -0.149547, z: 0.104191}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box1
    primitives:
    - type: box
      dimensions: [0.053044, 0.071743, 0.217947]
    primitive_poses:
    - position: {x: 0.470299, y: 0.388414, z: 0.108974}
      orientation: {x: 0.0, y: 0.0, z: -0.999868, w: 0.016249}
  - header: {frame_id: panda_link0}
    id: cylinder2
    primitives:
    - type: cylinder
      dimensions: [0.233043, 0.049865]
    primitive_poses:
    - position: {x: 0.365315, y: 0.253675, z: 0.116521}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder3
    primitives:
    - type: cylinder
      dimensions: [0.24868, 0.049947]
    primitive_poses:
    - position: {x: 0.654471, y: 0.377695, z: 0.12434}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
