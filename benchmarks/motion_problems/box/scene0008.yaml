name: box_0008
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
      dimensions: [0.316001, 0.333744, 0.015]
    primitive_poses:
    - position: {x: 0.584699, y: 0.02024, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: -0.232251, w: 0.972656}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.333744, 0.157774]
    primitive_poses:
    - position: {x: 0.450434, y: 0.088236, z: 0.078887}
      orientation: {x: 0.0, y: 0.0, z: -0.232251, w: 0.972656}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.333744, 0.157774]
    primitive_poses:
    - position: {x: 0.718963, y: -0.047757, z: 0.078887}
      orientation: {x: 0.0, y: 0.0, z: -0.232251, w: 0.972656}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.286001, 0.015, 0.157774]
    primitive_poses:
    - position: {x: 0.512695, y: -0.121939, z: 0.078887}
      orientation: {x: 0.0, y: 0.0, z: -0.232251, w: 0.972656}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.286001, 0.015, 0.157774]
    primitive_poses:
    - position: {x: 0.656703, y: 0.162418, z: 0.078887}
      orientation: {x: 0.0, y: 0.0, z: -0.232251, w: 0.972656}
is_diff: false
