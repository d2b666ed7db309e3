name: bookshelf_tall_0024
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
      dimensions: [0.26, 0.510618, 0.012]
    primitive_poses:
    - position: {x: 0.670532, y: 0.009333, z: 0.035601}
      orientation: {x: 0.0, y: 0.0, z: -0.062493, w: 0.998045}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.510618, 0.012]
    primitive_poses:
    - position: {x: 0.670532, y: 0.009333, z: 0.304448}
      orientation: {x: 0.0, y: 0.0, z: -0.062493, w: 0.998045}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.510618, 0.012]
    primitive_poses:
    - position: {x: 0.670532, y: 0.009333, z: 0.565349}
      orientation: {x: 0.0, y: 0.0, z: -0.062493, w: 0.998045}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.510618, 0.012]
    primitive_poses:
    - position: {x: 0.670532, y: 0.009333, z: 0.786344}
      orientation: {x: 0.0, y: 0.0, z: -0.062493, w: 0.998045}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.510618, 0.012]
    primitive_poses:
    - position: {x: 0.670532, y: 0.009333, z: 1.0108}
      orientation: {x: 0.0, y: 0.0, z: -0.062493, w: 0.998045}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.0168]
    primitive_poses:
    - position: {x: 0.703128, y: 0.268601, z: 0.5084}
      orientation: {x: 0.0, y: 0.0, z: -0.062493, w: 0.998045}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.0168]
    primitive_poses:
    - position: {x: 0.637936, y: -0.249936, z: 0.5084}
      orientation: {x: 0.0, y: 0.0, z: -0.062493, w: 0.998045}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.534618, 1.0168]
    primitive_poses:
    - position: {x: 0.80547, y: -0.007632, z: 0.5084}
      orientation: {x: 0.0, y: 0.0, z: -0.062493, w: 0.998045}
  - header: {frame_id: panda_link0}
    id: divider
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.268847]
    primitive_poses:
    - position: {x: 0.676928, y: 0.060202, z: 0.176024}
      orientation: {x: 0.0, y: 0.0, z: -0.062493, w: 0.998045}
is_diff: false
