name: bookshelf_tall_0009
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
      dimensions: [0.26, 0.55833, 0.012]
    primitive_poses:
    - position: {x: 0.608903, y: -0.366411, z: 0.042664}
      orientation: {x: 0.0, y: 0.0, z: -0.183113, w: 0.983092}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.55833, 0.012]
    primitive_poses:
    - position: {x: 0.608903, y: -0.366411, z: 0.263479}
      orientation: {x: 0.0, y: 0.0, z: -0.183113, w: 0.983092}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.55833, 0.012]
    primitive_poses:
    - position: {x: 0.608903, y: -0.366411, z: 0.528193}
      orientation: {x: 0.0, y: 0.0, z: -0.183113, w: 0.983092}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.55833, 0.012]
    primitive_poses:
    - position: {x: 0.608903, y: -0.366411, z: 0.761715}
      orientation: {x: 0.0, y: 0.0, z: -0.183113, w: 0.983092}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.55833, 0.012]
    primitive_poses:
    - position: {x: 0.608903, y: -0.366411, z: 0.983748}
      orientation: {x: 0.0, y: 0.0, z: -0.183113, w: 0.983092}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.989748]
    primitive_poses:
    - position: {x: 0.711571, y: -0.10037, z: 0.494874}
      orientation: {x: 0.0, y: 0.0, z: -0.183113, w: 0.983092}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.989748]
    primitive_poses:
    - position: {x: 0.506234, y: -0.632453, z: 0.494874}
      orientation: {x: 0.0, y: 0.0, z: -0.183113, w: 0.983092}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.58233, 0.989748]
    primitive_poses:
    - position: {x: 0.735782, y: -0.415376, z: 0.494874}
      orientation: {x: 0.0, y: 0.0, z: -0.183113, w: 0.983092}
  - header: {frame_id: panda_link0}
    id: divider
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.233522]
    primitive_poses:
    - position: {x: 0.59883, y: -0.392512, z: 0.650954}
      orientation: {x: 0.0, y: 0.0, z: -0.183113, w: 0.983092}
is_diff: false
