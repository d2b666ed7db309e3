name: box_0001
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
      dimensions: [0.252137, 0.258025, 0.015]
    primitive_poses:
    - position: {x: 0.602145, y: 0.180207, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: 0.112853, w: 0.993612}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.258025, 0.149913]
    primitive_poses:
    - position: {x: 0.486597, y: 0.153616, z: 0.074957}
      orientation: {x: 0.0, y: 0.0, z: 0.112853, w: 0.993612}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.258025, 0.149913]
    primitive_poses:
    - position: {x: 0.717694, y: 0.206798, z: 0.074957}
      orientation: {x: 0.0, y: 0.0, z: 0.112853, w: 0.993612}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.222137, 0.015, 0.149913]
    primitive_poses:
    - position: {x: 0.629396, y: 0.06179, z: 0.074957}
      orientation: {x: 0.0, y: 0.0, z: 0.112853, w: 0.993612}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.222137, 0.015, 0.149913]
    primitive_poses:
    - position: {x: 0.574894, y: 0.298625, z: 0.074957}
      orientation: {x: 0.0, y: 0.0, z: 0.112853, w: 0.993612}
is_diff: false
