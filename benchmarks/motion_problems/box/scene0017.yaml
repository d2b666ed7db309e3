name: box_0017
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
      dimensions: [0.261908, 0.311537, 0.015]
    primitive_poses:
    - position: {x: 0.474745, y: 0.066694, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: 0.112198, w: 0.993686}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.311537, 0.127023]
    primitive_poses:
    - position: {x: 0.354399, y: 0.039166, z: 0.063511}
      orientation: {x: 0.0, y: 0.0, z: 0.112198, w: 0.993686}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.311537, 0.127023]
    primitive_poses:
    - position: {x: 0.595091, y: 0.094222, z: 0.063511}
      orientation: {x: 0.0, y: 0.0, z: 0.112198, w: 0.993686}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.231908, 0.015, 0.127023]
    primitive_poses:
    - position: {x: 0.507805, y: -0.077842, z: 0.063511}
      orientation: {x: 0.0, y: 0.0, z: 0.112198, w: 0.993686}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.231908, 0.015, 0.127023]
    primitive_poses:
    - position: {x: 0.441684, y: 0.21123, z: 0.063511}
      orientation: {x: 0.0, y: 0.0, z: 0.112198, w: 0.993686}
is_diff: false
