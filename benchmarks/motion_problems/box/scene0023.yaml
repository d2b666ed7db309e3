name: box_0023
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
      dimensions: [0.2406, 0.328415, 0.015]
    primitive_poses:
    - position: {x: 0.504825, y: -0.226564, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: 0.217693, w: 0.976017}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.328415, 0.135449]
    primitive_poses:
    - position: {x: 0.402716, y: -0.274497, z: 0.067725}
      orientation: {x: 0.0, y: 0.0, z: 0.217693, w: 0.976017}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.328415, 0.135449]
    primitive_poses:
    - position: {x: 0.606934, y: -0.17863, z: 0.067725}
      orientation: {x: 0.0, y: 0.0, z: 0.217693, w: 0.976017}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.2106, 0.015, 0.135449]
    primitive_poses:
    - position: {x: 0.571417, y: -0.368418, z: 0.067725}
      orientation: {x: 0.0, y: 0.0, z: 0.217693, w: 0.976017}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.2106, 0.015, 0.135449]
    primitive_poses:
    - position: {x: 0.438233, y: -0.084709, z: 0.067725}
      orientation: {x: 0.0, y: 0.0, z: 0.217693, w: 0.976017}
is_diff: false
