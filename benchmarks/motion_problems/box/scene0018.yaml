name: box_0018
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
    id: box_floor
    primitives:
    - type: box
      dimensions: [0.257714, 0.338201, 0.015]
    primitive_poses:
    - position: {x: 0.520668, y: 0.215915, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: 0.144176, w: 0.989552}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.338201, 0.166945]
    primitive_poses:
    - position: {x: 0.404356, y: 0.181287, z: 0.083473}
      orientation: {x: 0.0, y: 0.0, z: 0.144176, w: 0.989552}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.338201, 0.166945]
    primitive_poses:
    - position: {x: 0.63698, y: 0.250543, z: 0.083473}
      orientation: {x: 0.0, y: 0.0, z: 0.144176, w: 0.989552}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.227714, 0.015, 0.166945]
    primitive_poses:
    - position: {x: 0.566779, y: 0.061033, z: 0.083473}
      orientation: {x: 0.0, y: 0.0, z: 0.144176, w: 0.989552}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.227714, 0.015, 0.166945]
    primitive_poses:
    - position: {x: 0.474557, y: 0.370798, z: 0.083473}
      orientation: {x: 0.0, y: 0.0, z: 0.144176, w: 0.989552}
is_diff: false
