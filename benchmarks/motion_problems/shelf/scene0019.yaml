name: shelf_0019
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
      dimensions: [0.3, 0.667, 0.02]
    primitive_poses:
    - position: {x: 0.639793, y: 0.39777, z: 0.058483}
      orientation: {x: 0.0, y: 0.0, z: 0.208859, w: 0.977946}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.667, 0.02]
    primitive_poses:
    - position: {x: 0.639793, y: 0.39777, z: 0.428558}
      orientation: {x: 0.0, y: 0.0, z: 0.208859, w: 0.977946}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.667, 0.02]
    primitive_poses:
    - position: {x: 0.639793, y: 0.39777, z: 0.800693}
      orientation: {x: 0.0, y: 0.0, z: 0.208859, w: 0.977946}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.810693]
    primitive_poses:
    - position: {x: 0.499471, y: 0.711302, z: 0.405347}
      orientation: {x: 0.0, y: 0.0, z: 0.208859, w: 0.977946}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.810693]
    primitive_poses:
    - position: {x: 0.780114, y: 0.084238, z: 0.405347}
      orientation: {x: 0.0, y: 0.0, z: 0.208859, w: 0.977946}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.707, 0.810693]
    primitive_poses:
    - position: {x: 0.785834, y: 0.463131, z: 0.405347}
      orientation: {x: 0.0, y: 0.0, z: 0.208859, w: 0.977946}
is_diff: false
