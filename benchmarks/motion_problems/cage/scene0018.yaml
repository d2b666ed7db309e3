name: cage_0018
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
      dimensions: [0.025, 0.025, 0.448939]
    primitive_poses:
    - position: {x: 0.342153, y: -0.316791, z: 0.224469}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.448939]
    primitive_poses:
    - position: {x: 0.342153, y: 0.103209, z: 0.224469}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.448939]
    primitive_poses:
    - position: {x: 0.701767, y: -0.316791, z: 0.224469}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.448939]
    primitive_poses:
    - position: {x: 0.701767, y: 0.103209, z: 0.224469}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.45
    primitives:
    - type: box
      dimensions: [0.384614, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.52196, y: -0.316791, z: 0.448939}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.45
    primitives:
    - type: box
      dimensions: [0.025, 0.445, 0.025]
    primitive_poses:
    - position: {x: 0.342153, y: -0.106791, z: 0.448939}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.45
    primitives:
    - type: box
      dimensions: [0.384614, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.52196, y: 0.103209, z: 0.448939}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.45
    primitives:
    - type: box
      dimensions: [0.025, 0.445, 0.025]
    primitive_poses:
    - position: {x: 0.701767, y: -0.106791, z: 0.448939}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.20
    primitives:
    - type: box
      dimensions: [0.384614, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.52196, y: -0.316791, z: 0.198906}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.20
    primitives:
    - type: box
      dimensions: [0.025, 0.445, 0.025]
    primitive_poses:
    - position: {x: 0.342153, y: -0.106791, z: 0.198906}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.20
    primitives:
    - type: box
      dimensions: [0.384614, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.52196, y: 0.103209, z: 0.198906}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
