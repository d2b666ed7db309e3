name: bookshelf_tall_0014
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
      dimensions: [0.26, 0.502838, 0.012]
    primitive_poses:
    - position: {x: 0.720628, y: -0.177366, z: 0.018972}
      orientation: {x: 0.0, y: 0.0, z: -0.215367, w: 0.976533}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.502838, 0.012]
    primitive_poses:
    - position: {x: 0.720628, y: -0.177366, z: 0.291955}
      orientation: {x: 0.0, y: 0.0, z: -0.215367, w: 0.976533}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.502838, 0.012]
    primitive_poses:
    - position: {x: 0.720628, y: -0.177366, z: 0.524698}
      orientation: {x: 0.0, y: 0.0, z: -0.215367, w: 0.976533}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.502838, 0.012]
    primitive_poses:
    - position: {x: 0.720628, y: -0.177366, z: 0.773069}
      orientation: {x: 0.0, y: 0.0, z: -0.215367, w: 0.976533}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.502838, 0.012]
    primitive_poses:
    - position: {x: 0.720628, y: -0.177366, z: 1.034832}
      orientation: {x: 0.0, y: 0.0, z: -0.215367, w: 0.976533}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.040832]
    primitive_poses:
    - position: {x: 0.828905, y: 0.056174, z: 0.520416}
      orientation: {x: 0.0, y: 0.0, z: -0.215367, w: 0.976533}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.040832]
    primitive_poses:
    - position: {x: 0.612351, y: -0.410905, z: 0.520416}
      orientation: {x: 0.0, y: 0.0, z: -0.215367, w: 0.976533}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.526838, 1.040832]
    primitive_poses:
    - position: {x: 0.844012, y: -0.234571, z: 0.520416}
      orientation: {x: 0.0, y: 0.0, z: -0.215367, w: 0.976533}
is_diff: false
