name: table_pick_0031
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
      dimensions: [0.232352, 0.035097]
    primitive_poses:
    - position: {x: 0.4696, y: 0.376344, z: 0.116176}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder1
    primitives:
    - type: cylinder
      dimensions: [0.192314, 0.049126]
    primitive_poses:
    - position: {x: 0.623468, y: -0.423711, z: 0.096157}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box2
    primitives:
    - type: box
      dimensions: [0.115719, 0.119292, 0.230867]
    primitive_poses:
    - position: {x: 0.745188, y: 0.167302, z: 0.115433}
      orientation: {x: 0.0, y: 0.0, z: 0.944415, w: 0.328757}
is_diff: false
