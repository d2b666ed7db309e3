name: cage_0031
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
      dimensions: [0.025, 0.025, 0.410677]
    primitive_poses:
    - position: {x: 0.440786, y: -0.376693, z: 0.205338}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.410677]
    primitive_poses:
    - position: {x: 0.440786, y: 0.006592, z: 0.205338}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.410677]
    primitive_poses:
    - position: {x: 0.752537, y: -0.376693, z: 0.205338}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.410677]
    primitive_poses:
    - position: {x: 0.752537, y: 0.006592, z: 0.205338}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.41
    primitives:
    - type: box
      dimensions: [0.336751, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.596661, y: -0.376693, z: 0.410677}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.41
    primitives:
    - type: box
      dimensions: [0.025, 0.408285, 0.025]
    primitive_poses:
    - position: {x: 0.440786, y: -0.18505, z: 0.410677}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.41
    primitives:
    - type: box
      dimensions: [0.336751, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.596661, y: 0.006592, z: 0.410677}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.41
    primitives:
    - type: box
      dimensions: [0.025, 0.408285, 0.025]
    primitive_poses:
    - position: {x: 0.752537, y: -0.18505, z: 0.410677}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.23
    primitives:
    - type: box
      dimensions: [0.336751, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.596661, y: -0.376693, z: 0.22934}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.23
    primitives:
    - type: box
      dimensions: [0.025, 0.408285, 0.025]
    primitive_poses:
    - position: {x: 0.440786, y: -0.18505, z: 0.22934}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.23
    primitives:
    - type: box
      dimensions: [0.336751, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.596661, y: 0.006592, z: 0.22934}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.23
    primitives:
    - type: box
      dimensions: [0.025, 0.408285, 0.025]
    primitive_poses:
    - position: {x: 0.752537, y: -0.18505, z: 0.22934}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
