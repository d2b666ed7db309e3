name: cage_0021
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
      dimensions: [0.025, 0.025, 0.476424]
    primitive_poses:
    - position: {x: 0.360798, y: -0.022898, z: 0.238212}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.476424]
    primitive_poses:
    - position: {x: 0.360798, y: 0.363384, z: 0.238212}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.476424]
    primitive_poses:
    - position: {x: 0.757409, y: -0.022898, z: 0.238212}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.476424]
    primitive_poses:
    - position: {x: 0.757409, y: 0.363384, z: 0.238212}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.48
    primitives:
    - type: box
      dimensions: [0.42161, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.559104, y: -0.022898, z: 0.476424}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.48
    primitives:
    - type: box
      dimensions: [0.025, 0.411282, 0.025]
    primitive_poses:
    - position: {x: 0.360798, y: 0.170243, z: 0.476424}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.48
    primitives:
    - type: box
      dimensions: [0.42161, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.559104, y: 0.363384, z: 0.476424}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.48
    primitives:
    - type: box
      dimensions: [0.025, 0.411282, 0.025]
    primitive_poses:
    - position: {x: 0.757409, y: 0.170243, z: 0.476424}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.29
    primitives:
    - type: box
      dimensions: [0.42161, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.559104, y: -0.022898, z: 0.287195}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.29
    primitives:
    - type: box
      dimensions: [0.025, 0.411282, 0.025]
    primitive_poses:
    - position: {x: 0.360798, y: 0.170243, z: 0.287195}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.29
    primitives:
    - type: box
      dimensions: [0.42161, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.559104, y: 0.363384, z: 0.287195}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
