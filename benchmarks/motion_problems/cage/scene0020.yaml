name: cage_0020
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
      dimensions: [0.025, 0.025, 0.363839]
    primitive_poses:
    - position: {x: 0.4331, y: -0.273803, z: 0.181919}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.363839]
    primitive_poses:
    - position: {x: 0.4331, y: 0.030423, z: 0.181919}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.363839]
    primitive_poses:
    - position: {x: 0.734283, y: -0.273803, z: 0.181919}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.363839]
    primitive_poses:
    - position: {x: 0.734283, y: 0.030423, z: 0.181919}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.36
    primitives:
    - type: box
      dimensions: [0.326183, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.583691, y: -0.273803, z: 0.363839}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.36
    primitives:
    - type: box
      dimensions: [0.025, 0.329226, 0.025]
    primitive_poses:
    - position: {x: 0.4331, y: -0.12169, z: 0.363839}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.36
    primitives:
    - type: box
      dimensions: [0.326183, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.583691, y: 0.030423, z: 0.363839}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.36
    primitives:
    - type: box
      dimensions: [0.025, 0.329226, 0.025]
    primitive_poses:
    - position: {x: 0.734283, y: -0.12169, z: 0.363839}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.16
    primitives:
    - type: box
      dimensions: [0.326183, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.583691, y: -0.273803, z: 0.162962}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.16
    primitives:
    - type: box
      dimensions: [0.025, 0.329226, 0.025]
    primitive_poses:
    - position: {x: 0.4331, y: -0.12169, z: 0.162962}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.16
    primitives:
    - type: box
      dimensions: [0.326183, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.583691, y: 0.030423, z: 0.162962}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.16
    primitives:
    - type: box
      dimensions: [0.025, 0.329226, 0.025]
    primitive_poses:
    - position: {x: 0.734283, y: -0.12169, z: 0.162962}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
