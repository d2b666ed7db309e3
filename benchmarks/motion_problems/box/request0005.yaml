group_name: panda_arm
allowed_planning_time: 5.0
num_planning_attempts: 1
max_velocity_scaling_factor: 1.0
max_acceleration_scaling_factor: 1.0
start_state:
  joint_state:
    header: {frame_id: panda_link0}
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.050795, 0.640283, -0.113509, -1.88961, 0.11705, 2.523565, -0.87836]
goal_constraints:
- name: ''
  joint_constraints:
  - {joint_name: panda_joint1, position: -0.479096, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint2, position: 1.014004, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint3, position: -0.027783, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint4, position: -1.154847, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint5, position: 0.028534, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint6, position: 2.168489, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint7, position: 1.470287, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
