name: box_0016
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
      dimensions: [0.248346, 0.301281, 0.015]
    primitive_poses:
    - position: {x: 0.47463, y: 0.138733, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: -0.188079, w: 0.982154}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.301281, 0.184632]
    primitive_poses:
    - position: {x: 0.366212, y: 0.181837, z: 0.092316}
      orientation: {x: 0.0, y: 0.0, z: -0.188079, w: 0.982154}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.301281, 0.184632]
    primitive_poses:
    - position: {x: 0.583049, y: 0.095629, z: 0.092316}
      orientation: {x: 0.0, y: 0.0, z: -0.188079, w: 0.982154}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.218346, 0.015, 0.184632]
    primitive_poses:
    - position: {x: 0.421748, y: 0.005719, z: 0.092316}
      orientation: {x: 0.0, y: 0.0, z: -0.188079, w: 0.982154}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.218346, 0.015, 0.184632]
    primitive_poses:
    - position: {x: 0.527513, y: 0.271747, z: 0.092316}
      orientation: {x: 0.0, y: 0.0, z: -0.188079, w: 0.982154}
is_diff: false
