name: box_0011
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
      dimensions: [0.287448, 0.289666, 0.015]
    primitive_poses:
    - position: {x: 0.619296, y: -0.164773, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: -0.275456, w: 0.961314}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.289666, 0.219546]
    primitive_poses:
    - position: {x: 0.503744, y: -0.092628, z: 0.109773}
      orientation: {x: 0.0, y: 0.0, z: -0.275456, w: 0.961314}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.289666, 0.219546]
    primitive_poses:
    - position: {x: 0.734848, y: -0.236917, z: 0.109773}
      orientation: {x: 0.0, y: 0.0, z: -0.275456, w: 0.961314}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.257448, 0.015, 0.219546]
    primitive_poses:
    - position: {x: 0.546564, y: -0.281265, z: 0.109773}
      orientation: {x: 0.0, y: 0.0, z: -0.275456, w: 0.961314}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.257448, 0.015, 0.219546]
    primitive_poses:
    - position: {x: 0.692027, y: -0.048281, z: 0.109773}
      orientation: {x: 0.0, y: 0.0, z: -0.275456, w: 0.961314}
is_diff: false
