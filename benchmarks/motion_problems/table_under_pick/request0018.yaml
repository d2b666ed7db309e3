group_name: panda_arm
allowed_planning_time: 5.0
num_planning_attempts: 1
max_velocity_scaling_factor: 1.0
max_acceleration_scaling_factor: 1.0
start_state:
  joint_state:
    header: {frame_id: panda_link0}
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.57751, 0.33134, 0.934563, -2.623958, -2.815614, 1.785824, 0.434293]
goal_constraints:
- name: ''
  joint_constraints:
  - {joint_name: panda_joint1, position: 0.136724, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint2, position: 0.047542, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint3, position: -0.052438, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint4, position: -1.688638, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint5, position: 0.002525, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint6, position: 1.736114, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint7, position: 0.343897, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
