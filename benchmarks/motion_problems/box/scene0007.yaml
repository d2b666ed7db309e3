name: box_0007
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
    id: box_floor
    primitives:
    - type: box
      dimensions: [0.277685, 0.224423, 0.015]
    primitive_poses:
    - position: {x: 0.499962, y: -0.001142, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: 0.115331, w: 0.993327}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.224423, 0.166424]
    primitive_poses:
    - position: {x: 0.372113, y: -0.031236, z: 0.083212}
      orientation: {x: 0.0, y: 0.0, z: 0.115331, w: 0.993327}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.224423, 0.166424]
    primitive_poses:
    - position: {x: 0.62781, y: 0.028951, z: 0.083212}
      orientation: {x: 0.0, y: 0.0, z: 0.115331, w: 0.993327}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.247685, 0.015, 0.166424]
    primitive_poses:
    - position: {x: 0.523954, y: -0.103068, z: 0.083212}
      orientation: {x: 0.0, y: 0.0, z: 0.115331, w: 0.993327}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.247685, 0.015, 0.166424]
    primitive_poses:
    - position: {x: 0.47597, y: 0.100784, z: 0.083212}
      orientation: {x: 0.0, y: 0.0, z: 0.115331, w: 0.993327}
is_diff: false
