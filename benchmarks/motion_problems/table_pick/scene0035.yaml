name: table_pick_0035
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
      dimensions: [0.092235, 0.084316, 0.165419]
    primitive_poses:
    - position: {x: 0.495396, y: -0.311579, z: 0.08271}
      orientation: {x: 0.0, y: 0.0, z: -0.994775, w: 0.102096}
  - header: {frame_id: panda_link0}
    id: box1
    primitives:
    - type: box
      dimensions: [0.057772, 0.059272, 0.079428]
    primitive_poses:
    - position: {x: 0.417538, y: 0.27098, z: 0.039714}
      orientation: {x: 0.0, y: 0.0, z: 0.993368, w: 0.114981}
  - header: {frame_id: panda_link0}
    id: cylinder2
    primitives:
    - type: cylinder
      dimensions: [0.161473, 0.023768]
    primitive_poses:
    - position: {x: 0.654558, y: -0.035122, z: 0.080737}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder3
    primitives:
    - type: cylinder
      dimensions: [0.077951, 0.058864]
    primitive_poses:
    - position: {x: 0.670581, y: 0.40251, z: 0.038975}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
