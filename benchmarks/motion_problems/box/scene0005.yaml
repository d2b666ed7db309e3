name: box_0005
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
      dimensions: [0.295292, 0.247655, 0.015]
    primitive_poses:
    - position: {x: 0.61889, y: -0.087398, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: -0.072209, w: 0.99739}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.247655, 0.144269]
    primitive_poses:
    - position: {x: 0.480206, y: -0.067211, z: 0.072134}
      orientation: {x: 0.0, y: 0.0, z: -0.072209, w: 0.99739}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.247655, 0.144269]
    primitive_poses:
    - position: {x: 0.757575, y: -0.107584, z: 0.072134}
      orientation: {x: 0.0, y: 0.0, z: -0.072209, w: 0.99739}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.265292, 0.015, 0.144269]
    primitive_poses:
    - position: {x: 0.602135, y: -0.202512, z: 0.072134}
      orientation: {x: 0.0, y: 0.0, z: -0.072209, w: 0.99739}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.265292, 0.015, 0.144269]
    primitive_poses:
    - position: {x: 0.635646, y: 0.027717, z: 0.072134}
      orientation: {x: 0.0, y: 0.0, z: -0.072209, w: 0.99739}
is_diff: false
