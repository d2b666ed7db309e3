name: cage_0017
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
      dimensions: [0.025, 0.025, 0.376746]
    primitive_poses:
    - position: {x: 0.342248, y: -0.142791, z: 0.188373}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.376746]
    primitive_poses:
    - position: {x: 0.342248, y: 0.162397, z: 0.188373}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.376746]
    primitive_poses:
    - position: {x: 0.700733, y: -0.142791, z: 0.188373}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.376746]
    primitive_poses:
    - position: {x: 0.700733, y: 0.162397, z: 0.188373}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.38
    primitives:
    - type: box
      dimensions: [0.383485, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.521491, y: -0.142791, z: 0.376746}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.38
    primitives:
    - type: box
      dimensions: [0.025, 0.330188, 0.025]
    primitive_poses:
    - position: {x: 0.342248, y: 0.009803, z: 0.376746}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.38
    primitives:
    - type: box
      dimensions: [0.383485, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.521491, y: 0.162397, z: 0.376746}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.38
    primitives:
    - type: box
      dimensions: [0.025, 0.330188, 0.025]
    primitive_poses:
    - position: {x: 0.700733, y: 0.009803, z: 0.376746}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
