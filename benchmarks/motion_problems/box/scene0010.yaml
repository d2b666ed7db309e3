name: box_0010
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
      dimensions: [0.314283, 0.300876, 0.015]
    primitive_poses:
    - position: {x: 0.523988, y: 0.242517, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: 0.295082, w: 0.955472}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.300876, 0.214272]
    primitive_poses:
    - position: {x: 0.400406, y: 0.158136, z: 0.107136}
      orientation: {x: 0.0, y: 0.0, z: 0.295082, w: 0.955472}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.300876, 0.214272]
    primitive_poses:
    - position: {x: 0.64757, y: 0.326897, z: 0.107136}
      orientation: {x: 0.0, y: 0.0, z: 0.295082, w: 0.955472}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.284283, 0.015, 0.214272]
    primitive_poses:
    - position: {x: 0.604589, y: 0.124471, z: 0.107136}
      orientation: {x: 0.0, y: 0.0, z: 0.295082, w: 0.955472}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.284283, 0.015, 0.214272]
    primitive_poses:
    - position: {x: 0.443388, y: 0.360563, z: 0.107136}
      orientation: {x: 0.0, y: 0.0, z: 0.295082, w: 0.955472}
is_diff: false
