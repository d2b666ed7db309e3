name: box_0012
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
      dimensions: [0.249547, 0.281412, 0.015]
    primitive_poses:
    - position: {x: 0.548009, y: -0.164437, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: -0.050344, w: 0.998732}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.281412, 0.157772]
    primitive_poses:
    - position: {x: 0.43133, y: -0.152644, z: 0.078886}
      orientation: {x: 0.0, y: 0.0, z: -0.050344, w: 0.998732}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.281412, 0.157772]
    primitive_poses:
    - position: {x: 0.664689, y: -0.17623, z: 0.078886}
      orientation: {x: 0.0, y: 0.0, z: -0.050344, w: 0.998732}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.219547, 0.015, 0.157772]
    primitive_poses:
    - position: {x: 0.534614, y: -0.296968, z: 0.078886}
      orientation: {x: 0.0, y: 0.0, z: -0.050344, w: 0.998732}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.219547, 0.015, 0.157772]
    primitive_poses:
    - position: {x: 0.561405, y: -0.031906, z: 0.078886}
      orientation: {x: 0.0, y: 0.0, z: -0.050344, w: 0.998732}
is_diff: false
