name: table_pick_0004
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
    id: cylinder0
    primitives:
    - type: cylinder
      dimensions: [0.187483, 0.024611]
    primitive_poses:
    - position: {x: 0.620642, y: 0.141211, z: 0.093742}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box1
    primitives:
    - type: box
      dimensions: [0.07027, 0.049517, 0.086569]
    primitive_poses:
    - position: {x: 0.617681, y: -0.444061, z: 0.043284}
      orientation: {x: 0.0, y: 0.0, z: -0.227461, w: 0.973787}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.051506, 0.099912, 0.1917]
    primitive_poses:
    - position: {x: 0.599447, y: -0.110283, z: 0.09585}
      orientation: {x: 0.0, y: 0.0, z: 0.505598, w: 0.862769}
  - header: {frame_id: panda_link0}
    id: cylinder3
    primitives:
    - type: cylinder
      dimensions: [0.121127, 0.050062]
    primitive_poses:
    - position: {x: 0.415577, y: 0.170372, z: 0.060564}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
