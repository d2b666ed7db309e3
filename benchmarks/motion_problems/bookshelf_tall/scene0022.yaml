name: bookshelf_tall_0022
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
      dimensions: [0.26, 0.531454, 0.012]
    primitive_poses:
    - position: {x: 0.560648, y: -0.37941, z: 0.027416}
      orientation: {x: 0.0, y: 0.0, z: -0.252034, w: 0.967718}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.531454, 0.012]
    primitive_poses:
    - position: {x: 0.560648, y: -0.37941, z: 0.280546}
      orientation: {x: 0.0, y: 0.0, z: -0.252034, w: 0.967718}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.531454, 0.012]
    primitive_poses:
    - position: {x: 0.560648, y: -0.37941, z: 0.528402}
      orientation: {x: 0.0, y: 0.0, z: -0.252034, w: 0.967718}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.531454, 0.012]
    primitive_poses:
    - position: {x: 0.560648, y: -0.37941, z: 0.777832}
      orientation: {x: 0.0, y: 0.0, z: -0.252034, w: 0.967718}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.531454, 0.012]
    primitive_poses:
    - position: {x: 0.560648, y: -0.37941, z: 1.04217}
      orientation: {x: 0.0, y: 0.0, z: -0.252034, w: 0.967718}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.04817]
    primitive_poses:
    - position: {x: 0.693195, y: -0.142204, z: 0.524085}
      orientation: {x: 0.0, y: 0.0, z: -0.252034, w: 0.967718}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.04817]
    primitive_poses:
    - position: {x: 0.428101, y: -0.616616, z: 0.524085}
      orientation: {x: 0.0, y: 0.0, z: -0.252034, w: 0.967718}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.555454, 1.04817]
    primitive_poses:
    - position: {x: 0.67937, y: -0.44575, z: 0.524085}
      orientation: {x: 0.0, y: 0.0, z: -0.252034, w: 0.967718}
  - header: {frame_id: panda_link0}
    id: divider
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.25313]
    primitive_poses:
    - position: {x: 0.550652, y: -0.397299, z: 0.159981}
      orientation: {x: 0.0, y: 0.0, z: -0.252034, w: 0.967718}
is_diff: false
