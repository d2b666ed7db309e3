name: shelf_0016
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
      dimensions: [0.3, 0.648804, 0.02]
    primitive_poses:
    - position: {x: 0.738416, y: 0.332833, z: 0.076415}
      orientation: {x: 0.0, y: 0.0, z: 0.194271, w: 0.980948}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.3, 0.648804, 0.02]
    primitive_poses:
    - position: {x: 0.738416, y: 0.332833, z: 0.384041}
      orientation: {x: 0.0, y: 0.0, z: 0.194271, w: 0.980948}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.3, 0.648804, 0.02]
    primitive_poses:
    - position: {x: 0.738416, y: 0.332833, z: 0.726322}
      orientation: {x: 0.0, y: 0.0, z: 0.194271, w: 0.980948}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.736322]
    primitive_poses:
    - position: {x: 0.610963, y: 0.641993, z: 0.368161}
      orientation: {x: 0.0, y: 0.0, z: 0.194271, w: 0.980948}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.3, 0.02, 0.736322]
    primitive_poses:
    - position: {x: 0.86587, y: 0.023672, z: 0.368161}
      orientation: {x: 0.0, y: 0.0, z: 0.194271, w: 0.980948}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.02, 0.688804, 0.736322]
    primitive_poses:
    - position: {x: 0.886339, y: 0.393815, z: 0.368161}
      orientation: {x: 0.0, y: 0.0, z: 0.194271, w: 0.980948}
is_diff: false
