name: cage_0034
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
      dimensions: [0.025, 0.025, 0.453175]
    primitive_poses:
    - position: {x: 0.436215, y: -0.245178, z: 0.226587}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.453175]
    primitive_poses:
    - position: {x: 0.436215, y: 0.173085, z: 0.226587}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.453175]
    primitive_poses:
    - position: {x: 0.737549, y: -0.245178, z: 0.226587}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.453175]
    primitive_poses:
    - position: {x: 0.737549, y: 0.173085, z: 0.226587}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.45
    primitives:
    - type: box
      dimensions: [0.326334, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.586882, y: -0.245178, z: 0.453175}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.45
    primitives:
    - type: box
      dimensions: [0.025, 0.443263, 0.025]
    primitive_poses:
    - position: {x: 0.436215, y: -0.036046, z: 0.453175}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.45
    primitives:
    - type: box
      dimensions: [0.326334, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.586882, y: 0.173085, z: 0.453175}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.45
    primitives:
    - type: box
      dimensions: [0.025, 0.443263, 0.025]
    primitive_poses:
    - position: {x: 0.737549, y: -0.036046, z: 0.453175}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.20
    primitives:
    - type: box
      dimensions: [0.326334, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.586882, y: -0.245178, z: 0.198877}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.20
    primitives:
    - type: box
      dimensions: [0.025, 0.443263, 0.025]
    primitive_poses:
    - position: {x: 0.436215, y: -0.036046, z: 0.198877}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.20
    primitives:
    - type: box
      dimensions: [0.326334, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.586882, y: 0.173085, z: 0.198877}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.20
    primitives:
    - type: box
      dimensions: [0.025, 0.443263, 0.025]
    primitive_poses:
    - position: {x: 0.737549, y: -0.036046, z: 0.198877}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
