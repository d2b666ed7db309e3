name: table_pick_0028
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
    id: cylinder0
    primitives:
    - type: cylinder
      dimensions: [0.23296, 0.050817]
    primitive_poses:
    - position: {x: 0.696494, y: -0.087411, z: 0.11648}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box1
    primitives:
    - type: box
      dimensions: [0.062596, 0.1167, 0.128371]
    primitive_poses:
    - position: {x: 0.533203, y: -0.104208, z: 0.064186}
      orientation: {x: 0.0, y: 0.0, z: -0.794735, w: 0.606957}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.069915, 0.047623, 0.122806]
    primitive_poses:
    - position: {x: 0.53343, y: -0.2892, z: 0.061403}
      orientation: {x: 0.0, y: 0.0, z: -0.974367, w: 0.224964}
is_diff: false
