name: cage_0010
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
    id: post0
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.454295]
    primitive_poses:
    - position: {x: 0.399441, y: -0.110243, z: 0.227148}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.454295]
    primitive_poses:
    - position: {x: 0.399441, y: 0.306375, z: 0.227148}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.454295]
    primitive_poses:
    - position: {x: 0.728805, y: -0.110243, z: 0.227148}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.454295]
    primitive_poses:
    - position: {x: 0.728805, y: 0.306375, z: 0.227148}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.45
    primitives:
    - type: box
      dimensions: [0.354364, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.564123, y: -0.110243, z: 0.454295}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.45
    primitives:
    - type: box
      dimensions: [0.025, 0.441618, 0.025]
    primitive_poses:
    - position: {x: 0.399441, y: 0.098066, z: 0.454295}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.45
    primitives:
    - type: box
      dimensions: [0.354364, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.564123, y: 0.306375, z: 0.454295}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.45
    primitives:
    - type: box
      dimensions: [0.025, 0.441618, 0.025]
    primitive_poses:
    - position: {x: 0.728805, y: 0.098066, z: 0.454295}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.17
    primitives:
    - type: box
      dimensions: [0.354364, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.564123, y: -0.110243, z: 0.172263}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.17
    primitives:
    - type: box
      dimensions: [0.025, 0.441618, 0.025]
    primitive_poses:
    - position: {x: 0.399441, y: 0.098066, z: 0.172263}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.17
    primitives:
    - type: box
      dimensions: [0.354364, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.564123, y: 0.306375, z: 0.172263}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.17
    primitives:
    - type: box
      dimensions: [0.025, 0.441618, 0.025]
    primitive_poses:
    - position: {x: 0.728805, y: 0.098066, z: 0.172263}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
