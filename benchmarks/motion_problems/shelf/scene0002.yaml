name: shelf_0002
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
      dimensions: [0.3, 0.835298, 0.02]
    primitive_poses:
    - position: {x: 0.755573, y: -0.148106, z: 0.000691}
      orientation: {x: 0.0, y: 0.0, z: -0.02785, w: 0.999612}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.835298, 0.02]
    primitive_poses:
    - position: {x: 0.755573, y: -0.148106, z: 0.355174}
      orientation: {x: 0.0, y: 0.0, z: -0.02785, w: 0.999612}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.835298, 0.02]
    primitive_poses:
    - position: {x: 0.755573, y: -0.148106, z: 0.716222}
      orientation: {x: 0.0, y: 0.0, z: -0.02785, w: 0.999612}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.726222]
    primitive_poses:
    - position: {x: 0.779384, y: 0.278879, z: 0.363111}
      orientation: {x: 0.0, y: 0.0, z: -0.02785, w: 0.999612}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.726222]
    primitive_poses:
    - position: {x: 0.731762, y: -0.575092, z: 0.363111}
      orientation: {x: 0.0, y: 0.0, z: -0.02785, w: 0.999612}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.875298, 0.726222]
    primitive_poses:
    - position: {x: 0.915325, y: -0.157015, z: 0.363111}
      orientation: {x: 0.0, y: 0.0, z: -0.02785, w: 0.999612}
is_diff: false
