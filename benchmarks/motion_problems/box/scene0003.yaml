name: box_0003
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
      dimensions: [0.273041, 0.318897, 0.015]
    primitive_poses:
    - position: {x: 0.561201, y: 0.246611, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: 0.191671, w: 0.981459}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.318897, 0.154907]
    primitive_poses:
    - position: {x: 0.44166, y: 0.198069, z: 0.077453}
      orientation: {x: 0.0, y: 0.0, z: 0.191671, w: 0.981459}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.318897, 0.154907]
    primitive_poses:
    - position: {x: 0.680741, y: 0.295153, z: 0.077453}
      orientation: {x: 0.0, y: 0.0, z: 0.191671, w: 0.981459}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.243041, 0.015, 0.154907]
    primitive_poses:
    - position: {x: 0.618369, y: 0.105827, z: 0.077453}
      orientation: {x: 0.0, y: 0.0, z: 0.191671, w: 0.981459}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.243041, 0.015, 0.154907]
    primitive_poses:
    - position: {x: 0.504032, y: 0.387395, z: 0.077453}
      orientation: {x: 0.0, y: 0.0, z: 0.191671, w: 0.981459}
is_diff: false
