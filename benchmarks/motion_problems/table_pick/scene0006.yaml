name: table_pick_0006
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
      dimensions: [0.241267, 0.056484]
    primitive_poses:
    - position: {x: 0.681957, y: 0.021507, z: 0.120633}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box1
    primitives:
    - type: box
      dimensions: [0.089299, 0.061697, 0.074474]
    primitive_poses:
    - position: {x: 0.726944, y: 0.272022, z: 0.037237}
      orientation: {x: 0.0, y: 0.0, z: -0.353027, w: 0.935613}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.081347, 0.071601, 0.2209]
    primitive_poses:
    - position: {x: 0.419531, y: 0.235954, z: 0.11045}
      orientation: {x: 0.0, y: 0.0, z: 0.790185, w: 0.612869}
is_diff: false
