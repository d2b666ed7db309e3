# Hand-written MoveIt planning scene with known contents (tests/test_moveit_yaml.py).
name: basic
robot_model_name: panda
fixed_frame_transforms:            # ignored by the loader
  - header: {frame_id: panda_link0}
    child_frame_id: panda_link0
    transform:
      translation: {x: 0.0, y: 0.0, z: 0.0}
      rotation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
robot_state:                       # ignored by the scene loader
  joint_state:
    name: [panda_joint1]
    position: [0.0]
world:
  collision_objects:
    - header: {frame_id: panda_link0}
      id: table
      primitives:
        - type: box
          dimensions: [1.0, 1.2, 0.05]
      primitive_poses:
        - position: {x: 0.6, y: 0.0, z: -0.025}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    - header: {frame_id: panda_link0}
      id: ball
      primitives:
        - type: sphere
          dimensions: [0.05]
      primitive_poses:
        - position: {x: 0.4, y: 0.3, z: 0.3}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
    - header: {frame_id: panda_link0}
      id: can                      # cylinder: dimensions [height, radius]; axis turned from z to -y
      primitives:
        - type: cylinder
          dimensions: [0.2, 0.04]
      primitive_poses:
        - position: {x: 0.5, y: -0.3, z: 0.1}
          orientation: {x: 0.7071068, y: 0.0, z: 0.0, w: 0.7071068}
    - header: {frame_id: panda_link0}
      id: rack                     # object pose + two primitives relative to it
      pose:
        position: {x: 0.3, y: 0.0, z: 0.5}
        orientation: {x: 0.0, y: 0.0, z: 0.7071068, w: 0.7071068}
      primitives:
        - type: 1                  # SolidPrimitive.BOX
          dimensions: [0.1, 0.02, 0.3]
        - type: BOX
          dimensions: [0.1, 0.02, 0.3]
      primitive_poses:
        - position: {x: 0.1, y: 0.0, z: 0.0}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
        - position: {x: -0.1, y: 0.0, z: 0.0}
          orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
is_diff: false
