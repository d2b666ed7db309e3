# Hand-written MotionPlanRequest: joints in a shuffled order, finger joints included (ignored).
group_name: panda_arm
allowed_planning_time: 5.0
num_planning_attempts: 1
start_state:
  joint_state:
    header: {frame_id: panda_link0}
    name: [panda_joint3, panda_joint1, panda_finger_joint1, panda_joint2, panda_joint4, panda_joint7, panda_joint6,
           panda_joint5, panda_finger_joint2]
    position: [0.3, 0.1, 0.04, 0.2, -2.0, 0.7, 1.6, 0.5, 0.04]
goal_constraints:
  - name: ''
    joint_constraints:
      - {joint_name: panda_joint7, position: 0.8, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
      - {joint_name: panda_joint1, position: -0.5, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
      - {joint_name: panda_joint2, position: 0.3, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
      - {joint_name: panda_joint3, position: -0.2, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
      - {joint_name: panda_joint4, position: -1.8, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
      - {joint_name: panda_joint5, position: 0.1, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
      - {joint_name: panda_joint6, position: 2.0, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - name: second goal, ignored
    joint_constraints:
      - {joint_name: panda_joint1, position: 1.0}
