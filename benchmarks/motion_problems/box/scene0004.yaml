name: box_0004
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
      dimensions: [0.290235, 0.265721, 0.015]
    primitive_poses:
    - position: {x: 0.51033, y: -0.123461, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: -0.137054, w: 0.990564}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.265721, 0.192816]
    primitive_poses:
    - position: {x: 0.377883, y: -0.086095, z: 0.096408}
      orientation: {x: 0.0, y: 0.0, z: -0.137054, w: 0.990564}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.265721, 0.192816]
    primitive_poses:
    - position: {x: 0.642778, y: -0.160827, z: 0.096408}
      orientation: {x: 0.0, y: 0.0, z: -0.137054, w: 0.990564}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.260235, 0.015, 0.192816]
    primitive_poses:
    - position: {x: 0.476292, y: -0.244112, z: 0.096408}
      orientation: {x: 0.0, y: 0.0, z: -0.137054, w: 0.990564}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.260235, 0.015, 0.192816]
    primitive_poses:
    - position: {x: 0.544368, y: -0.00281, z: 0.096408}
      orientation: {x: 0.0, y: 0.0, z: -0.137054, w: 0.990564}
is_diff: false
