name: box_0015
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
      dimensions: [0.283696, 0.339302, 0.015]
    primitive_poses:
    - position: {x: 0.491227, y: -0.016034, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: -0.038983, w: 0.99924}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.339302, 0.148277]
    primitive_poses:
    - position: {x: 0.357287, y: -0.005568, z: 0.074139}
      orientation: {x: 0.0, y: 0.0, z: -0.038983, w: 0.99924}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.339302, 0.148277]
    primitive_poses:
    - position: {x: 0.625166, y: -0.026501, z: 0.074139}
      orientation: {x: 0.0, y: 0.0, z: -0.038983, w: 0.99924}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.253696, 0.015, 0.148277]
    primitive_poses:
    - position: {x: 0.478594, y: -0.177692, z: 0.074139}
      orientation: {x: 0.0, y: 0.0, z: -0.038983, w: 0.99924}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.253696, 0.015, 0.148277]
    primitive_poses:
    - position: {x: 0.503859, y: 0.145624, z: 0.074139}
      orientation: {x: 0.0, y: 0.0, z: -0.038983, w: 0.99924}
is_diff: false
