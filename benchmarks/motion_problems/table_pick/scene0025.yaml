name: table_pick_0025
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
      dimensions: [0.088766, 0.045435]
    primitive_poses:
    - position: {x: 0.671239, y: 0.314598, z: 0.044383}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box1
    primitives:
    - type: box
      dimensions: [0.071253, 0.098939, 0.119704]
    primitive_poses:
    - position: {x: 0.377778, y: 0.399872, z: 0.059852}
      orientation: {x: 0.0, y: 0.0, z: 0.226169, w: 0.974088}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.075028, 0.082028, 0.225459]
    primitive_poses:
    - position: {x: 0.677933, y: 0.067488, z: 0.11273}
      orientation: {x: 0.0, y: 0.0, z: -0.937585, w: 0.347756}
  - header: {frame_id: panda_link0}
    id: cylinder3
    primitives:
    - type: cylinder
      dimensions: [0.243137, 0.045128]
    primitive_poses:
    - position: {x: 0.469933, y: -0.023205, z: 0.121568}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
