name: table_pick_0013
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
      dimensions: [0.077406, 0.089786, 0.079952]
    primitive_poses:
    - position: {x: 0.523234, y: 0.278483, z: 0.039976}
      orientation: {x: 0.0, y: 0.0, z: 0.516424, w: 0.856333}
  - header: {frame_id: panda_link0}
    id: box1
    primitives:
    - type: box
      dimensions: [0.049996, 0.083337, 0.238948]
    primitive_poses:
    - position: {x: 0.506939, y: -0.271542, z: 0.119474}
      orientation: {x: 0.0, y: 0.0, z: -0.796092, w: 0.605176}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.073804, 0.084173, 0.169986]
    primitive_poses:
    - position: {x: 0.670302, y: 0.171645, z: 0.084993}
      orientation: {x: 0.0, y: 0.0, z: 0.737143, w: 0.675736}
  - header: {frame_id: panda_link0}
    id: box3
    primitives:
    - type: box
      dimensions: [0.078505, 0.083874, 0.117778]
    primitive_poses:
    - position: {x: 0.741014, y: -0.38391, z: 0.058889}
      orientation: {x: 0.0, y: 0.0, z: 0.549142, w: 0.835729}
  - header: {frame_id: panda_link0}
    id: cylinder4
    primitives:
    - type: cylinder
      dimensions: [0.150179, 0.023368]
    primitive_poses:
    - position: {x: 0.485485, y: -0.430872, z: 0.075089}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder5
    primitives:
    - type: cylinder
      dimensions: [0.162119, 0.054546]
    primitive_poses:
    - position: {x: 0.638885, y: -0.133254, z: 0.08106}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
