name: bookshelf_tall_0003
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
      dimensions: [0.26, 0.63293, 0.012]
    primitive_poses:
    - position: {x: 0.759813, y: 0.109372, z: 0.018515}
      orientation: {x: 0.0, y: 0.0, z: 0.198656, w: 0.980069}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.63293, 0.012]
    primitive_poses:
    - position: {x: 0.759813, y: 0.109372, z: 0.251844}
      orientation: {x: 0.0, y: 0.0, z: 0.198656, w: 0.980069}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.63293, 0.012]
    primitive_poses:
    - position: {x: 0.759813, y: 0.109372, z: 0.516016}
      orientation: {x: 0.0, y: 0.0, z: 0.198656, w: 0.980069}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.63293, 0.012]
    primitive_poses:
    - position: {x: 0.759813, y: 0.109372, z: 0.791887}
      orientation: {x: 0.0, y: 0.0, z: 0.198656, w: 0.980069}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.63293, 0.012]
    primitive_poses:
    - position: {x: 0.759813, y: 0.109372, z: 1.071437}
      orientation: {x: 0.0, y: 0.0, z: 0.198656, w: 0.980069}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.077437]
    primitive_poses:
    - position: {x: 0.634247, y: 0.406386, z: 0.538718}
      orientation: {x: 0.0, y: 0.0, z: 0.198656, w: 0.980069}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.077437]
    primitive_poses:
    - position: {x: 0.885379, y: -0.187641, z: 0.538718}
      orientation: {x: 0.0, y: 0.0, z: 0.198656, w: 0.980069}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.65693, 1.077437]
    primitive_poses:
    - position: {x: 0.885079, y: 0.16233, z: 0.538718}
      orientation: {x: 0.0, y: 0.0, z: 0.198656, w: 0.980069}
  - header: {frame_id: panda_link0}
    id: divider
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 0.233329]
    primitive_poses:
    - position: {x: 0.745609, y: 0.142971, z: 0.14118}
      orientation: {x: 0.0, y: 0.0, z: 0.198656, w: 0.980069}
is_diff: false
