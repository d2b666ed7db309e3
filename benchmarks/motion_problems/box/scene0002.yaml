name: box_0002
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
      dimensions: [0.269705, 0.311832, 0.015]
    primitive_poses:
    - position: {x: 0.566729, y: 0.067419, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: -0.033798, w: 0.999429}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.311832, 0.137945]
    primitive_poses:
    - position: {x: 0.439667, y: 0.076022, z: 0.068972}
      orientation: {x: 0.0, y: 0.0, z: -0.033798, w: 0.999429}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.311832, 0.137945]
    primitive_poses:
    - position: {x: 0.693791, y: 0.058815, z: 0.068972}
      orientation: {x: 0.0, y: 0.0, z: -0.033798, w: 0.999429}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.239705, 0.015, 0.137945]
    primitive_poses:
    - position: {x: 0.556702, y: -0.080658, z: 0.068972}
      orientation: {x: 0.0, y: 0.0, z: -0.033798, w: 0.999429}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.239705, 0.015, 0.137945]
    primitive_poses:
    - position: {x: 0.576756, y: 0.215495, z: 0.068972}
      orientation: {x: 0.0, y: 0.0, z: -0.033798, w: 0.999429}
is_diff: false
