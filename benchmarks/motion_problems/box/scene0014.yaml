name: box_0014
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
      dimensions: [0.256458, 0.331222, 0.015]
    primitive_poses:
    - position: {x: 0.45199, y: 0.097978, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: -0.280737, w: 0.959785}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.331222, 0.215458]
    primitive_poses:
    - position: {x: 0.350292, y: 0.163038, z: 0.107729}
      orientation: {x: 0.0, y: 0.0, z: -0.280737, w: 0.959785}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.331222, 0.215458]
    primitive_poses:
    - position: {x: 0.553689, y: 0.032917, z: 0.107729}
      orientation: {x: 0.0, y: 0.0, z: -0.280737, w: 0.959785}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.226458, 0.015, 0.215458]
    primitive_poses:
    - position: {x: 0.366785, y: -0.035211, z: 0.107729}
      orientation: {x: 0.0, y: 0.0, z: -0.280737, w: 0.959785}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.226458, 0.015, 0.215458]
    primitive_poses:
    - position: {x: 0.537196, y: 0.231166, z: 0.107729}
      orientation: {x: 0.0, y: 0.0, z: -0.280737, w: 0.959785}
is_diff: false
