name: table_pick_0033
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
    id: box0
    primitives:
    - type: box
      dimensions: [0.113064, 0.108649, 0.140833]
    primitive_poses:
    - position: {x: 0.629049, y: 0.235869, z: 0.070417}
      orientation: {x: 0.0, y: 0.0, z: -0.398552, w: 0.917146}
  - header: {frame_id: panda_link0}
    id: cylinder1
    primitives:
    - type: cylinder
      dimensions: [0.195516, 0.039743]
    primitive_poses:
    - position: {x: 0.418839, y: 0.31379, z: 0.097758}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.11764, 0.065314, 0.215899]
    primitive_poses:
    - position: {x: 0.691257, y: -0.384676, z: 0.10795}
      orientation: {x: 0.0, y: 0.0, z: 0.999994, w: 0.003516}
  - header: {frame_id: panda_link0}
    id: cylinder3
    primitives:
    - type: cylinder
      dimensions: [0.201644, 0.035452]
    primitive_poses:
    - position: {x: 0.375412, y: -0.096864, z: 0.100822}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
