name: box_0024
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
      dimensions: [0.276004, 0.283456, 0.015]
    primitive_poses:
    - position: {x: 0.493155, y: 0.175326, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: -0.250206, w: 0.968193}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.283456, 0.137716]
    primitive_poses:
    - position: {x: 0.378993, y: 0.238554, z: 0.068858}
      orientation: {x: 0.0, y: 0.0, z: -0.250206, w: 0.968193}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.283456, 0.137716]
    primitive_poses:
    - position: {x: 0.607317, y: 0.112098, z: 0.068858}
      orientation: {x: 0.0, y: 0.0, z: -0.250206, w: 0.968193}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.246004, 0.015, 0.137716]
    primitive_poses:
    - position: {x: 0.428122, y: 0.057904, z: 0.068858}
      orientation: {x: 0.0, y: 0.0, z: -0.250206, w: 0.968193}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.246004, 0.015, 0.137716]
    primitive_poses:
    - position: {x: 0.558188, y: 0.292748, z: 0.068858}
      orientation: {x: 0.0, y: 0.0, z: -0.250206, w: 0.968193}
is_diff: false
