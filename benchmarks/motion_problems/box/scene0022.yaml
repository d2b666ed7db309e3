name: box_0022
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
      dimensions: [0.307413, 0.253786, 0.015]
    primitive_poses:
    - position: {x: 0.489189, y: -0.161518, z: 0.0075}
      orientation: {x: 0.0, y: 0.0, z: -0.243997, w: 0.969776}
  - header: {frame_id: panda_link0}
    id: box_wall_x-1
    primitives:
    - type: box
      dimensions: [0.015, 0.253786, 0.173764]
    primitive_poses:
    - position: {x: 0.360391, y: -0.092326, z: 0.086882}
      orientation: {x: 0.0, y: 0.0, z: -0.243997, w: 0.969776}
  - header: {frame_id: panda_link0}
    id: box_wall_x+1
    primitives:
    - type: box
      dimensions: [0.015, 0.253786, 0.173764]
    primitive_poses:
    - position: {x: 0.617987, y: -0.230709, z: 0.086882}
      orientation: {x: 0.0, y: 0.0, z: -0.243997, w: 0.969776}
  - header: {frame_id: panda_link0}
    id: box_wall_y-1
    primitives:
    - type: box
      dimensions: [0.277413, 0.015, 0.173764]
    primitive_poses:
    - position: {x: 0.432687, y: -0.266695, z: 0.086882}
      orientation: {x: 0.0, y: 0.0, z: -0.243997, w: 0.969776}
  - header: {frame_id: panda_link0}
    id: box_wall_y+1
    primitives:
    - type: box
      dimensions: [0.277413, 0.015, 0.173764]
    primitive_poses:
    - position: {x: 0.545691, y: -0.056341, z: 0.086882}
      orientation: {x: 0.0, y: 0.0, z: -0.243997, w: 0.969776}
is_diff: false
