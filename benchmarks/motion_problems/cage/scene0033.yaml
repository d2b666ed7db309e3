name: cage_0033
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
      dimensions: [0.025, 0.025, 0.496465]
    primitive_poses:
    - position: {x: 0.379673, y: -0.326841, z: 0.248232}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.496465]
    primitive_poses:
    - position: {x: 0.379673, y: 0.064435, z: 0.248232}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.496465]
    primitive_poses:
    - position: {x: 0.738733, y: -0.326841, z: 0.248232}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.496465]
    primitive_poses:
    - position: {x: 0.738733, y: 0.064435, z: 0.248232}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.50
    primitives:
    - type: box
      dimensions: [0.38406, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.559203, y: -0.326841, z: 0.496465}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.50
    primitives:
    - type: box
      dimensions: [0.025, 0.416276, 0.025]
    primitive_poses:
    - position: {x: 0.379673, y: -0.131203, z: 0.496465}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.50
    primitives:
    - type: box
      dimensions: [0.38406, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.559203, y: 0.064435, z: 0.496465}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.50
    primitives:
    - type: box
      dimensions: [0.025, 0.416276, 0.025]
    primitive_poses:
    - position: {x: 0.738733, y: -0.131203, z: 0.496465}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.22
    primitives:
    - type: box
      dimensions: [0.38406, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.559203, y: -0.326841, z: 0.221379}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.22
    primitives:
    - type: box
      dimensions: [0.025, 0.416276, 0.025]
    primitive_poses:
    - position: {x: 0.379673, y: -0.131203, z: 0.221379}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.22
    primitives:
    - type: box
      dimensions: [0.38406, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.559203, y: 0.064435, z: 0.221379}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.22
    primitives:
    - type: box
      dimensions: [0.025, 0.416276, 0.025]
    primitive_poses:
    - position: {x: 0.738733, y: -0.131203, z: 0.221379}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
