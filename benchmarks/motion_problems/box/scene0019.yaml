name: box_0019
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
      dimensions: [0.314555, 0.223357, 0.015]
    primitive_poses:
    - position: {x: 0.453827, y: 0.165545, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: -0.091052, w: 0.995846}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.223357, 0.174323]
    primitive_poses:
    - position: {x: 0.306533, y: 0.192707, z: 0.087162}
      orientation: {x: 0.0, y: 0.0, z: -0.091052, w: 0.995846}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.223357, 0.174323]
    primitive_poses:
    - position: {x: 0.60112, y: 0.138383, z: 0.087162}
      orientation: {x: 0.0, y: 0.0, z: -0.091052, w: 0.995846}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.284555, 0.015, 0.174323]
    primitive_poses:
    - position: {x: 0.434934, y: 0.063094, z: 0.087162}
      orientation: {x: 0.0, y: 0.0, z: -0.091052, w: 0.995846}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.284555, 0.015, 0.174323]
    primitive_poses:
    - position: {x: 0.472719, y: 0.267996, z: 0.087162}
      orientation: {x: 0.0, y: 0.0, z: -0.091052, w: 0.995846}
is_diff: false
