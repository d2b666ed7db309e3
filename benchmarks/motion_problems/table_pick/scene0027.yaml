name: table_pick_0027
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
      dimensions: [0.223018, 0.048508]
    primitive_poses:
    - position: {x: 0.38737, y: 0.178291, z: 0.111509}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box1
    primitives:
    - type: box
      dimensions: [0.093812, 0.072092, 0.234407]
    primitive_poses:
    - position: {x: 0.659243, y: -0.126219, z: 0.117204}
      orientation: {x: 0.0, y: 0.0, z: 0.229273, w: 0.973362}
  - header: {frame_id: panda_link0}
    id: cylinder2
    primitives:
    - type: cylinder
      dimensions: [0.202569, 0.033636]
    primitive_poses:
    - position: {x: 0.384441, y: -0.071407, z: 0.101285}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
