name: bookshelf_tall_0020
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
      dimensions: [0.26, 0.615875, 0.012]
    primitive_poses:
    - position: {x: 0.629242, y: -0.24353, z: 0.060622}
      orientation: {x: 0.0, y: 0.0, z: -0.146729, w: 0.989177}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.615875, 0.012]
    primitive_poses:
    - position: {x: 0.629242, y: -0.24353, z: 0.318242}
      orientation: {x: 0.0, y: 0.0, z: -0.146729, w: 0.989177}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.615875, 0.012]
    primitive_poses:
    - position: {x: 0.629242, y: -0.24353, z: 0.551845}
      orientation: {x: 0.0, y: 0.0, z: -0.146729, w: 0.989177}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.615875, 0.012]
    primitive_poses:
    - position: {x: 0.629242, y: -0.24353, z: 0.824936}
      orientation: {x: 0.0, y: 0.0, z: -0.146729, w: 0.989177}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.615875, 0.012]
    primitive_poses:
    - position: {x: 0.629242, y: -0.24353, z: 1.075804}
      orientation: {x: 0.0, y: 0.0, z: -0.146729, w: 0.989177}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.081804]
    primitive_poses:
    - position: {x: 0.720372, y: 0.05689, z: 0.540902}
      orientation: {x: 0.0, y: 0.0, z: -0.146729, w: 0.989177}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.081804]
    primitive_poses:
    - position: {x: 0.538112, y: -0.543949, z: 0.540902}
      orientation: {x: 0.0, y: 0.0, z: -0.146729, w: 0.989177}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.639875, 1.081804]
    primitive_poses:
    - position: {x: 0.759386, y: -0.283008, z: 0.540902}
      orientation: {x: 0.0, y: 0.0, z: -0.146729, w: 0.989177}
  - header: {frame_id: panda_link0}
    id: divider
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.233603]
    primitive_poses:
    - position: {x: 0.625683, y: -0.255263, z: 0.441043}
      orientation: {x: 0.0, y: 0.0, z: -0.146729, w: 0.989177}
is_diff: false
