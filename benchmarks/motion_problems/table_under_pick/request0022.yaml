group_name: panda_arm
allowed_planning_time: 5.0
num_planning_attempts: 1
max_velocity_scaling_factor: 1.0
max_acceleration_scaling_factor: 1.0
start_state:
  joint_state:
    header: {frame_id: panda_link0}
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.18957, 0.591616, 0.519201, -2.472891, -2.8973, 1.637843, 0.479602]
goal_constraints:
- name: ''
  joint_constraints:
  - {joint_name: panda_joint1, position: 0.168168, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint2, position: 0.473782, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint3, position: 0.54447, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint4, position: -1.04696, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint5, position: -0.239989, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint6, position: 1.463427, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint7, position: 1.650627, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
