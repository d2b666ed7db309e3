name: bookshelf_tall_0005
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
      dimensions: [0.26, 0.596202, 0.012]
    primitive_poses:
    - position: {x: 0.615345, y: -0.230185, z: 0.017162}
      orientation: {x: 0.0, y: 0.0, z: -0.16814, w: 0.985763}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.596202, 0.012]
    primitive_poses:
    - position: {x: 0.615345, y: -0.230185, z: 0.261672}
      orientation: {x: 0.0, y: 0.0, z: -0.16814, w: 0.985763}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.596202, 0.012]
    primitive_poses:
    - position: {x: 0.615345, y: -0.230185, z: 0.506883}
      orientation: {x: 0.0, y: 0.0, z: -0.16814, w: 0.985763}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.596202, 0.012]
    primitive_poses:
    - position: {x: 0.615345, y: -0.230185, z: 0.749438}
      orientation: {x: 0.0, y: 0.0, z: -0.16814, w: 0.985763}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.596202, 0.012]
    primitive_poses:
    - position: {x: 0.615345, y: -0.230185, z: 1.00145}
      orientation: {x: 0.0, y: 0.0, z: -0.16814, w: 0.985763}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.00745]
    primitive_poses:
    - position: {x: 0.716152, y: 0.056722, z: 0.503725}
      orientation: {x: 0.0, y: 0.0, z: -0.16814, w: 0.985763}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.00745]
    primitive_poses:
    - position: {x: 0.514538, y: -0.517092, z: 0.503725}
      orientation: {x: 0.0, y: 0.0, z: -0.16814, w: 0.985763}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.620202, 1.00745]
    primitive_poses:
    - position: {x: 0.743655, y: -0.275268, z: 0.503725}
      orientation: {x: 0.0, y: 0.0, z: -0.16814, w: 0.985763}
  - header: {frame_id: panda_link0}
    id: divider
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.252011]
    primitive_poses:
    - position: {x: 0.586187, y: -0.313171, z: 0.881444}
      orientation: {x: 0.0, y: 0.0, z: -0.16814, w: 0.985763}
is_diff: false
