name: bookshelf_tall_0017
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
      dimensions: [0.26, 0.575423, 0.012]
    primitive_poses:
    - position: {x: 0.662537, y: 0.043599, z: 0.038117}
      orientation: {x: 0.0, y: 0.0, z: 0.083266, w: 0.996527}
  - header: {frame_id: panda_link0}
    id: board1
    primitives:
    - type: box
      dimensions: [0.26, 0.575423, 0.012]
    primitive_poses:
    - position: {x: 0.662537, y: 0.043599, z: 0.288999}
      orientation: {x: 0.0, y: 0.0, z: 0.083266, w: 0.996527}
  - header: {frame_id: panda_link0}
    id: board2
    primitives:
    - type: box
      dimensions: [0.26, 0.575423, 0.012]
    primitive_poses:
    - position: {x: 0.662537, y: 0.043599, z: 0.548952}
      orientation: {x: 0.0, y: 0.0, z: 0.083266, w: 0.996527}
  - header: {frame_id: panda_link0}
    id: board3
    primitives:
    - type: box
      dimensions: [0.26, 0.575423, 0.012]
    primitive_poses:
    - position: {x: 0.662537, y: 0.043599, z: 0.813296}
      orientation: {x: 0.0, y: 0.0, z: 0.083266, w: 0.996527}
  - header: {frame_id: panda_link0}
    id: board4
    primitives:
    - type: box
      dimensions: [0.26, 0.575423, 0.012]
    primitive_poses:
    - position: {x: 0.662537, y: 0.043599, z: 1.051415}
      orientation: {x: 0.0, y: 0.0, z: 0.083266, w: 0.996527}
  - header: {frame_id: panda_link0}
    id: side_left
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.057415]
    primitive_poses:
    - position: {x: 0.613795, y: 0.333238, z: 0.528707}
      orientation: {x: 0.0, y: 0.0, z: 0.083266, w: 0.996527}
  - header: {frame_id: panda_link0}
    id: side_right
    primitives:
    - type: box
      dimensions: [0.26, 0.012, 1.057415]
    primitive_poses:
    - position: {x: 0.711279, y: -0.246039, z: 0.528707}
      orientation: {x: 0.0, y: 0.0, z: 0.083266, w: 0.996527}
  - header: {frame_id: panda_link0}
    id: back
    primitives:
    - type: box
      dimensions: [0.012, 0.599423, 1.057415]
    primitive_poses:
    - position: {x: 0.796651, y: 0.066169, z: 0.528707}
      orientation: {x: 0.0, y: 0.0, z: 0.083266, w: 0.996527}
is_diff: false
