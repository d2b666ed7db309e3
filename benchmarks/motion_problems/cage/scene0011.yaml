name: cage_0011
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
      dimensions: [0.025, 0.025, 0.372109]
    primitive_poses:
    - position: {x: 0.373971, y: -0.322882, z: 0.186054}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.372109]
    primitive_poses:
    - position: {x: 0.373971, y: 0.121069, z: 0.186054}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.372109]
    primitive_poses:
    - position: {x: 0.689968, y: -0.322882, z: 0.186054}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.372109]
    primitive_poses:
    - position: {x: 0.689968, y: 0.121069, z: 0.186054}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.37
    primitives:
    - type: box
      dimensions: [0.340996, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.53197, y: -0.322882, z: 0.372109}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.37
    primitives:
    - type: box
      dimensions: [0.025, 0.468951, 0.025]
    primitive_poses:
    - position: {x: 0.373971, y: -0.100906, z: 0.372109}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.37
    primitives:
    - type: box
      dimensions: [0.340996, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.53197, y: 0.121069, z: 0.372109}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.37
    primitives:
    - type: box
      dimensions: [0.025, 0.468951, 0.025]
    primitive_poses:
    - position: {x: 0.689968, y: -0.100906, z: 0.372109}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.14
    primitives:
    - type: box
      dimensions: [0.340996, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.53197, y: -0.322882, z: 0.138307}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.14
    primitives:
    - type: box
      dimensions: [0.340996, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.53197, y: 0.121069, z: 0.138307}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.14
    primitives:
    - type: box
      dimensions: [0.025, 0.468951, 0.025]
    primitive_poses:
    - position: {x: 0.689968, y: -0.100906, z: 0.138307}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
