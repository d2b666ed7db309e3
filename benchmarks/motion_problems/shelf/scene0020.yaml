name: shelf_0020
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
      dimensions: [0.3, 0.773167, 0.02]
    primitive_poses:
    - position: {x: 0.721337, y: 0.053808, z: 0.099395}
      orientation: {x: 0.0, y: 0.0, z: 0.011091, w: 0.999938}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.773167, 0.02]
    primitive_poses:
    - position: {x: 0.721337, y: 0.053808, z: 0.411043}
      orientation: {x: 0.0, y: 0.0, z: 0.011091, w: 0.999938}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.773167, 0.02]
    primitive_poses:
    - position: {x: 0.721337, y: 0.053808, z: 0.76002}
      orientation: {x: 0.0, y: 0.0, z: 0.011091, w: 0.999938}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.77002]
    primitive_poses:
    - position: {x: 0.712541, y: 0.450294, z: 0.38501}
      orientation: {x: 0.0, y: 0.0, z: 0.011091, w: 0.999938}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.77002]
    primitive_poses:
    - position: {x: 0.730134, y: -0.342678, z: 0.38501}
      orientation: {x: 0.0, y: 0.0, z: 0.011091, w: 0.999938}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.813167, 0.77002]
    primitive_poses:
    - position: {x: 0.881298, y: 0.057357, z: 0.38501}
      orientation: {x: 0.0, y: 0.0, z: 0.011091, w: 0.999938}
is_diff: false
