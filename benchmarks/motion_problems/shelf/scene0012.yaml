name: shelf_0012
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
    id: board0
    primitives:
    - type: box
      dimensions: [0.3, 0.843423, 0.02]
    primitive_poses:
    - position: {x: 0.693388, y: 0.293333, z: 0.075933}
      orientation: {x: 0.0, y: 0.0, z: 0.181689, w: 0.983356}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.843423, 0.02]
    primitive_poses:
    - position: {x: 0.693388, y: 0.293333, z: 0.362759}
      orientation: {x: 0.0, y: 0.0, z: 0.181689, w: 0.983356}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.843423, 0.02]
    primitive_poses:
    - position: {x: 0.693388, y: 0.293333, z: 0.658445}
      orientation: {x: 0.0, y: 0.0, z: 0.181689, w: 0.983356}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.668445]
    primitive_poses:
    - position: {x: 0.539125, y: 0.696542, z: 0.334223}
      orientation: {x: 0.0, y: 0.0, z: 0.181689, w: 0.983356}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.668445]
    primitive_poses:
    - position: {x: 0.847652, y: -0.109876, z: 0.334223}
      orientation: {x: 0.0, y: 0.0, z: 0.181689, w: 0.983356}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.883423, 0.668445]
    primitive_poses:
    - position: {x: 0.842825, y: 0.350506, z: 0.334223}
      orientation: {x: 0.0, y: 0.0, z: 0.181689, w: 0.983356}
is_diff: false
