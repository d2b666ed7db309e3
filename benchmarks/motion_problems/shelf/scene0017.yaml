name: shelf_0017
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
    id: board0
    primitives:
    - type: box
      dimensions: [0.3, 0.730089, 0.02]
    primitive_poses:
    - position: {x: 0.820384, y: -0.047272, z: 0.070206}
      orientation: {x: 0.0, y: 0.0, z: 0.011924, w: 0.999929}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.730089, 0.02]
    primitive_poses:
    - position: {x: 0.820384, y: -0.047272, z: 0.42551}
      orientation: {x: 0.0, y: 0.0, z: 0.011924, w: 0.999929}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.730089, 0.02]
    primitive_poses:
    - position: {x: 0.820384, y: -0.047272, z: 0.767727}
      orientation: {x: 0.0, y: 0.0, z: 0.011924, w: 0.999929}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.777727]
    primitive_poses:
    - position: {x: 0.81144, y: 0.327666, z: 0.388863}
      orientation: {x: 0.0, y: 0.0, z: 0.011924, w: 0.999929}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.777727]
    primitive_poses:
    - position: {x: 0.829327, y: -0.42221, z: 0.388863}
      orientation: {x: 0.0, y: 0.0, z: 0.011924, w: 0.999929}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.770089, 0.777727]
    primitive_poses:
    - position: {x: 0.980338, y: -0.043456, z: 0.388863}
      orientation: {x: 0.0, y: 0.0, z: 0.011924, w: 0.999929}
is_diff: false
