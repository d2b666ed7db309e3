name: bookshelf_tall_0011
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
      dimensions: [0.26, 0.569583, 0.012]
    primitive_poses:
    - position: {x: 0.546584, y: -0.423341, z: 0.054935}
      orientation: {x: 0.0, y: 0.0, z: -0.185479, w: 0.982648}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.569583, 0.012]
    primitive_poses:
    - position: {x: 0.546584, y: -0.423341, z: 0.288741}
      orientation: {x: 0.0, y: 0.0, z: -0.185479, w: 0.982648}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.569583, 0.012]
    primitive_poses:
    - position: {x: 0.546584, y: -0.423341, z: 0.518158}
      orientation: {x: 0.0, y: 0.0, z: -0.185479, w: 0.982648}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.569583, 0.012]
    primitive_poses:
    - position: {x: 0.546584, y: -0.423341, z: 0.742485}
      orientation: {x: 0.0, y: 0.0, z: -0.185479, w: 0.982648}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.569583, 0.012]
    primitive_poses:
    - position: {x: 0.546584, y: -0.423341, z: 0.979178}
      orientation: {x: 0.0, y: 0.0, z: -0.185479, w: 0.982648}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.985178]
    primitive_poses:
    - position: {x: 0.652583, y: -0.152557, z: 0.492589}
      orientation: {x: 0.0, y: 0.0, z: -0.185479, w: 0.982648}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.985178]
    primitive_poses:
    - position: {x: 0.440584, y: -0.694125, z: 0.492589}
      orientation: {x: 0.0, y: 0.0, z: -0.185479, w: 0.982648}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.593583, 0.985178]
    primitive_poses:
    - position: {x: 0.673226, y: -0.472916, z: 0.492589}
      orientation: {x: 0.0, y: 0.0, z: -0.185479, w: 0.982648}
  - header: {frame_id: panda_link0}
    id: divider
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.224327]
    primitive_poses:
    - position: {x: 0.564083, y: -0.378638, z: 0.636322}
      orientation: {x: 0.0, y: 0.0, z: -0.185479, w: 0.982648}
is_diff: false
