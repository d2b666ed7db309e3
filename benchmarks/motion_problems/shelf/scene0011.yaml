name: shelf_0011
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
      dimensions: [0.3, 0.806425, 0.02]
    primitive_poses:
    - position: {x: 0.776806, y: 0.297229, z: 0.053627}
      orientation: {x: 0.0, y: 0.0, z: 0.134851, w: 0.990866}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.806425, 0.02]
    primitive_poses:
    - position: {x: 0.776806, y: 0.297229, z: 0.338384}
      orientation: {x: 0.0, y: 0.0, z: 0.134851, w: 0.990866}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.806425, 0.02]
    primitive_poses:
    - position: {x: 0.776806, y: 0.297229, z: 0.678397}
      orientation: {x: 0.0, y: 0.0, z: 0.134851, w: 0.990866}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.688397]
    primitive_poses:
    - position: {x: 0.666379, y: 0.695413, z: 0.344198}
      orientation: {x: 0.0, y: 0.0, z: 0.134851, w: 0.990866}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.688397]
    primitive_poses:
    - position: {x: 0.887232, y: -0.100955, z: 0.344198}
      orientation: {x: 0.0, y: 0.0, z: 0.134851, w: 0.990866}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.846425, 0.688397]
    primitive_poses:
    - position: {x: 0.930987, y: 0.339987, z: 0.344198}
      orientation: {x: 0.0, y: 0.0, z: 0.134851, w: 0.990866}
is_diff: false
