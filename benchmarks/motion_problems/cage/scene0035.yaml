name: cage_0035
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
      dimensions: [0.025, 0.025, 0.413327]
    primitive_poses:
    - position: {x: 0.291443, y: -0.098289, z: 0.206663}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.413327]
    primitive_poses:
    - position: {x: 0.291443, y: 0.232608, z: 0.206663}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.413327]
    primitive_poses:
    - position: {x: 0.710989, y: -0.098289, z: 0.206663}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.413327]
    primitive_poses:
    - position: {x: 0.710989, y: 0.232608, z: 0.206663}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.41
    primitives:
    - type: box
      dimensions: [0.444546, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.501216, y: -0.098289, z: 0.413327}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.41
    primitives:
    - type: box
      dimensions: [0.025, 0.355897, 0.025]
    primitive_poses:
    - position: {x: 0.291443, y: 0.06716, z: 0.413327}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.41
    primitives:
    - type: box
      dimensions: [0.444546, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.501216, y: 0.232608, z: 0.413327}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.41
    primitives:
    - type: box
      dimensions: [0.025, 0.355897, 0.025]
    primitive_poses:
    - position: {x: 0.710989, y: 0.06716, z: 0.413327}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.23
    primitives:
    - type: box
      dimensions: [0.444546, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.501216, y: -0.098289, z: 0.230065}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.23
    primitives:
    - type: box
      dimensions: [0.025, 0.355897, 0.025]
    primitive_poses:
    - position: {x: 0.291443, y: 0.06716, z: 0.230065}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.23
    primitives:
    - type: box
      dimensions: [0.444546, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.501216, y: 0.232608, z: 0.230065}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
