name: table_pick_0034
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
      dimensions: [0.198278, 0.020283]
    primitive_poses:
    - position: {x: 0.604641, y: 0.118102, z: 0.099139}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box1
    primitives:
    - type: box
      dimensions: [0.082641, 0.061026, 0.14821]
    primitive_poses:
    - position: {x: 0.626111, y: 0.411901, z: 0.074105}
      orientation: {x: 0.0, y: 0.0, z: 0.004178, w: 0.999991}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.092102, 0.043866, 0.221026]
    primitive_poses:
    - position: {x: 0.402026, y: 0.17707, z: 0.110513}
      orientation: {x: 0.0, y: 0.0, z: 0.241816, w: 0.970322}
  - header: {frame_id: panda_link0}
    id: box3
    primitives:
    - type: box
      dimensions: [0.062505, 0.052851, 0.126538]
    primitive_poses:
    - position: {x: 0.467364, y: -0.275794, z: 0.063269}
      orientation: {x: 0.0, y: 0.0, z: 0.158144, w: 0.987416}
  - header: {frame_id: panda_link0}
    id: box4
    primitives:
    - type: box
      dimensions: [0.079971, 0.108972, 0.182415]
    primitive_poses:
    - position: {x: 0.446061, y: 0.436275, z: 0.091207}
      orientation: {x: 0.0, y: 0.0, z: 0.700309, w: 0.71384}
is_diff: false
