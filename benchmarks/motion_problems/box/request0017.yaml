group_name: panda_arm
allowed_planning_time: 5.0
num_planning_attempts: 1
max_velocity_scaling_factor: 1.0
max_acceleration_scaling_factor: 1.0
start_state:
  joint_state:
    header: {frame_id: panda_link0}
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.098344, 0.21878, 0.048168, -2.481409, -0.024438, 2.699828, 0.727985]
goal_constraints:
- name: ''
  joint_constraints:
  - {joint_name: panda_joint1, position: 0.375952, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint2, position: 0.639961, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint3, position: 0.231658, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint4, position: -1.60725, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint5, position: -0.173908, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint6, position: 2.226933, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint7, position: 2.472708, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
