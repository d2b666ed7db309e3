name: shelf_0023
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
      dimensions: [0.3, 0.802894, 0.02]
    primitive_poses:
    - position: {x: 0.736619, y: 0.123502, z: 0.096474}
      orientation: {x: 0.0, y: 0.0, z: 0.018056, w: 0.999837}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.802894, 0.02]
    primitive_poses:
    - position: {x: 0.736619, y: 0.123502, z: 0.468143}
      orientation: {x: 0.0, y: 0.0, z: 0.018056, w: 0.999837}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.802894, 0.02]
    primitive_poses:
    - position: {x: 0.736619, y: 0.123502, z: 0.816186}
      orientation: {x: 0.0, y: 0.0, z: 0.018056, w: 0.999837}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.826186]
    primitive_poses:
    - position: {x: 0.721764, y: 0.534681, z: 0.413093}
      orientation: {x: 0.0, y: 0.0, z: 0.018056, w: 0.999837}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.826186]
    primitive_poses:
    - position: {x: 0.751475, y: -0.287677, z: 0.413093}
      orientation: {x: 0.0, y: 0.0, z: 0.018056, w: 0.999837}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.842894, 0.826186]
    primitive_poses:
    - position: {x: 0.896515, y: 0.129279, z: 0.413093}
      orientation: {x: 0.0, y: 0.0, z: 0.018056, w: 0.999837}
is_diff: false
