name: cage_0030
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
      dimensions: [0.025, 0.025, 0.424833]
    primitive_poses:
    - position: {x: 0.311636, y: -0.227753, z: 0.212416}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.424833]
    primitive_poses:
    - position: {x: 0.311636, y: 0.135027, z: 0.212416}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.424833]
    primitive_poses:
    - position: {x: 0.716912, y: -0.227753, z: 0.212416}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.424833]
    primitive_poses:
    - position: {x: 0.716912, y: 0.135027, z: 0.212416}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.42
    primitives:
    - type: box
      dimensions: [0.430276, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.514274, y: -0.227753, z: 0.424833}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.42
    primitives:
    - type: box
      dimensions: [0.025, 0.38778, 0.025]
    primitive_poses:
    - position: {x: 0.311636, y: -0.046363, z: 0.424833}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.42
    primitives:
    - type: box
      dimensions: [0.430276, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.514274, y: 0.135027, z: 0.424833}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.42
    primitives:
    - type: box
      dimensions: [0.025, 0.38778, 0.025]
    primitive_poses:
    - position: {x: 0.716912, y: -0.046363, z: 0.424833}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
