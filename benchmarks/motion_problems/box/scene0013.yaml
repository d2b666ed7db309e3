name: box_0013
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
      dimensions: [0.23651, 0.276068, 0.015]
    primitive_poses:
    - position: {x: 0.558784, y: -0.04581, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: -0.245428, w: 0.969415}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.276068, 0.19356]
    primitive_poses:
    - position: {x: 0.461371, y: 0.006891, z: 0.09678}
      orientation: {x: 0.0, y: 0.0, z: -0.245428, w: 0.969415}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.276068, 0.19356]
    primitive_poses:
    - position: {x: 0.656196, y: -0.098512, z: 0.09678}
      orientation: {x: 0.0, y: 0.0, z: -0.245428, w: 0.969415}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.20651, 0.015, 0.19356]
    primitive_poses:
    - position: {x: 0.49667, y: -0.160619, z: 0.09678}
      orientation: {x: 0.0, y: 0.0, z: -0.245428, w: 0.969415}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.20651, 0.015, 0.19356]
    primitive_poses:
    - position: {x: 0.620897, y: 0.068998, z: 0.09678}
      orientation: {x: 0.0, y: 0.0, z: -0.245428, w: 0.969415}
is_diff: false
