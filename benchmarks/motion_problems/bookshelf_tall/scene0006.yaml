name: bookshelf_tall_0006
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
      dimensions: [0.26, 0.566108, 0.012]
    primitive_poses:
    - position: {x: 0.690678, y: -0.298201, z: 0.045814}
      orientation: {x: 0.0, y: 0.0, z: -0.074993, w: 0.997184}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.566108, 0.012]
    primitive_poses:
    - position: {x: 0.690678, y: -0.298201, z: 0.283477}
      orientation: {x: 0.0, y: 0.0, z: -0.074993, w: 0.997184}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.566108, 0.012]
    primitive_poses:
    - position: {x: 0.690678, y: -0.298201, z: 0.533228}
      orientation: {x: 0.0, y: 0.0, z: -0.074993, w: 0.997184}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.566108, 0.012]
    primitive_poses:
    - position: {x: 0.690678, y: -0.298201, z: 0.78098}
      orientation: {x: 0.0, y: 0.0, z: -0.074993, w: 0.997184}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.566108, 0.012]
    primitive_poses:
    - position: {x: 0.690678, y: -0.298201, z: 1.031602}
      orientation: {x: 0.0, y: 0.0, z: -0.074993, w: 0.997184}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.037602]
    primitive_poses:
    - position: {x: 0.73391, y: -0.012399, z: 0.518801}
      orientation: {x: 0.0, y: 0.0, z: -0.074993, w: 0.997184}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.037602]
    primitive_poses:
    - position: {x: 0.647446, y: -0.584004, z: 0.518801}
      orientation: {x: 0.0, y: 0.0, z: -0.074993, w: 0.997184}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.590108, 1.037602]
    primitive_poses:
    - position: {x: 0.825148, y: -0.318542, z: 0.518801}
      orientation: {x: 0.0, y: 0.0, z: -0.074993, w: 0.997184}
is_diff: false
