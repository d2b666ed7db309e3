name: table_pick_0010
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
    id: box0
    primitives:
    - type: box
      dimensions: [0.047171, 0.084611, 0.103939]
    primitive_poses:
    - position: {x: 0.664847, y: 0.155452, z: 0.05197}
      orientation: {x: 0.0, y: 0.0, z: -0.78803, w: 0.615637}
  - header: {frame_id: panda_link0}
    id: box1
    primitives:
    - type: box
      dimensions: [0.047427, 0.064654, 0.171314]
    primitive_poses:
    - position: {x: 0.518366, y: 0.234944, z: 0.085657}
      orientation: {x: 0.0, y: 0.0, z: -0.813966, w: 0.580912}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.072639, 0.074097, 0.12176]
    primitive_poses:
    - position: {x: 0.568106, y: -0.069837, z: 0.06088}
      orientation: {x: 0.0, y: 0.0, z: -0.516773, w: 0.856123}
  - header: {frame_id: panda_link0}
    id: cylinder3
    primitives:
    - type: cylinder
      dimensions: [0.095, 0.053575]
    primitive_poses:
    - position: {x: 0.354517, y: -0.080409, z: 0.0475}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box4
    primitives:
    - type: box
      dimensions: [0.075167, 0.069525, 0.1501]
    primitive_poses:
    - position: {x: 0.647347, y: -0.339294, z: 0.07505}
      orientation: {x: 0.0, y: 0.0, z: 0.553469, w: 0.83287}
  - header: {frame_id: panda_link0}
    id: box5
    primitives:
    - type: box
      dimensions: [0.068691, 0.113765, 0.178695]
    primitive_poses:
    - position: {x: 0.398675, y: -0.405099, z: 0.089347}
      orientation: {x: 0.0, y: 0.0, z: -0.902272, w: 0.431167}
is_diff: false
