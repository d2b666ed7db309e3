name: box_0021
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
      dimensions: [0.28865, 0.31353, 0.015]
    primitive_poses:
    - position: {x: 0.476087, y: -0.132637, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: 0.098582, w: 0.995129}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.31353, 0.167031]
    primitive_poses:
    - position: {x: 0.341921, y: -0.159483, z: 0.083516}
      orientation: {x: 0.0, y: 0.0, z: 0.098582, w: 0.995129}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.31353, 0.167031]
    primitive_poses:
    - position: {x: 0.610252, y: -0.105792, z: 0.083516}
      orientation: {x: 0.0, y: 0.0, z: 0.098582, w: 0.995129}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.25865, 0.015, 0.167031]
    primitive_poses:
    - position: {x: 0.505373, y: -0.279001, z: 0.083516}
      orientation: {x: 0.0, y: 0.0, z: 0.098582, w: 0.995129}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.25865, 0.015, 0.167031]
    primitive_poses:
    - position: {x: 0.446801, y: 0.013726, z: 0.083516}
      orientation: {x: 0.0, y: 0.0, z: 0.098582, w: 0.995129}
is_diff: false
