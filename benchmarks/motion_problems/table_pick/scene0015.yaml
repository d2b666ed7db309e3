name: table_pick_0015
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
      dimensions: [0.091685, 0.057243]
    primitive_poses:
    - position: {x: 0.422541, y: -0.231373, z: 0.045843}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder1
    primitives:
    - type: cylinder
      dimensions: [0.206221, 0.036388]
    primitive_poses:
    - position: {x: 0.671012, y: -0.104539, z: 0.10311}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder2
    primitives:
    - type: cylinder
      dimensions: [0.091705, 0.024209]
    primitive_poses:
    - position: {x: 0.738709, y: 0.291162, z: 0.045852}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: cylinder3
    primitives:
    - type: cylinder
      dimensions: [0.221229, 0.024525]
    primitive_poses:
    - position: {x: 0.684563, y: 0.096988, z: 0.110614}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: box4
    primitives:
    - type: box
      dimensions: [0.082389, 0.092515, 0.190877]
    primitive_poses:
    - position: {x: 0.632892, y: -0.288948, z: 0.095439}
      orientation: {x: 0.0, y: 0.0, z: 0.449295, w: 0.893384}
  - header: {frame_id: panda_link0}
    id: cylinder5
    primitives:
    - type: cylinder
      dimensions: [0.117361, 0.045164]
    primitive_poses:
    - position: {x: 0.446308, y: -0.030584, z: 0.058681}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
