name: box_0009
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
      dimensions: [0.286676, 0.283151, 0.015]
    primitive_poses:
    - position: {x: 0.611496, y: -0.159265, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: 0.13324, w: 0.991084}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.283151, 0.126399]
    primitive_poses:
    - position: {x: 0.480481, y: -0.195141, z: 0.063199}
      orientation: {x: 0.0, y: 0.0, z: 0.13324, w: 0.991084}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.283151, 0.126399]
    primitive_poses:
    - position: {x: 0.74251, y: -0.12339, z: 0.063199}
      orientation: {x: 0.0, y: 0.0, z: 0.13324, w: 0.991084}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.256676, 0.015, 0.126399]
    primitive_poses:
    - position: {x: 0.646905, y: -0.28858, z: 0.063199}
      orientation: {x: 0.0, y: 0.0, z: 0.13324, w: 0.991084}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.256676, 0.015, 0.126399]
    primitive_poses:
    - position: {x: 0.576086, y: -0.02995, z: 0.063199}
      orientation: {x: 0.0, y: 0.0, z: 0.13324, w: 0.991084}
is_diff: false
