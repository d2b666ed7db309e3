start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.0, 0.0, 0.0, -1.5, 0.0, 1.5, 0.7]
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: 0.1}
      - {joint_name: panda_joint2, position: 0.1}
      - {joint_name: panda_joint3, position: 0.1}
      - {joint_name: panda_joint4, position: -1.4}
      - {joint_name: panda_joint5, position: 0.1}
      - {joint_name: panda_joint6, position: 1.4}
      - {joint_name: panda_joint7, position: 0.6}
      - {joint_name: panda_joint8_typo, position: 0.0}
