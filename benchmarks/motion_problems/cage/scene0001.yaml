name: cage_0001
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
    id: post0
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.367298]
    primitive_poses:
    - position: {x: 0.276046, y: -0.199907, z: 0.183649}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post1
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.367298]
    primitive_poses:
    - position: {x: 0.276046, y: 0.121858, z: 0.183649}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post2
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.367298]
    primitive_poses:
    - position: {x: 0.648201, y: -0.199907, z: 0.183649}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: post3
    primitives:
    - type: box
      dimensions: [0.025, 0.025, 0.367298]
    primitive_poses:
    - position: {x: 0.648201, y: 0.121858, z: 0.183649}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.37
    primitives:
    - type: box
      dimensions: [0.397155, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.462124, y: -0.199907, z: 0.367298}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.37
    primitives:
    - type: box
      dimensions: [0.025, 0.346765, 0.025]
    primitive_poses:
    - position: {x: 0.276046, y: -0.039025, z: 0.367298}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.37
    primitives:
    - type: box
      dimensions: [0.397155, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.462124, y: 0.121858, z: 0.367298}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.37
    primitives:
    - type: box
      dimensions: [0.025, 0.346765, 0.025]
    primitive_poses:
    - position: {x: 0.648201, y: -0.039025, z: 0.367298}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x-1_0.14
    primitives:
    - type: box
      dimensions: [0.397155, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.462124, y: -0.199907, z: 0.141594}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y-1_0.14
    primitives:
    - type: box
      dimensions: [0.025, 0.346765, 0.025]
    primitive_poses:
    - position: {x: 0.276046, y: -0.039025, z: 0.141594}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_x+1_0.14
    primitives:
    - type: box
      dimensions: [0.397155, 0.025, 0.025]
    primitive_poses:
    - position: {x: 0.462124, y: 0.121858, z: 0.141594}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
  - header: {frame_id: panda_link0}
    id: bar_y+1_0.14
    primitives:
    - type: box
      dimensions: [0.025, 0.346765, 0.025]
    primitive_poses:
    - position: {x: 0.648201, y: -0.039025, z: 0.141594}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
