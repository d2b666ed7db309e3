name: box_0006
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
      dimensions: [0.231226, 0.339884, 0.015]
    primitive_poses:
    - position: {x: 0.555064, y: 0.145799, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: -0.054182, w: 0.998531}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.339884, 0.120043]
    primitive_poses:
    - position: {x: 0.447586, y: 0.157497, z: 0.060022}
      orientation: {x: 0.0, y: 0.0, z: -0.054182, w: 0.998531}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.339884, 0.120043]
    primitive_poses:
    - position: {x: 0.662543, y: 0.134101, z: 0.060022}
      orientation: {x: 0.0, y: 0.0, z: -0.054182, w: 0.998531}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.201226, 0.015, 0.120043]
    primitive_poses:
    - position: {x: 0.537487, y: -0.015689, z: 0.060022}
      orientation: {x: 0.0, y: 0.0, z: -0.054182, w: 0.998531}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.201226, 0.015, 0.120043]
    primitive_poses:
    - position: {x: 0.572641, y: 0.307287, z: 0.060022}
      orientation: {x: 0.0, y: 0.0, z: -0.054182, w: 0.998531}
is_diff: false
