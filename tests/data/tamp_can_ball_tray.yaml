version: 1
# A can and a ball into a tray that is itself movable (the default): round footprints, a movable support
# whose walls the released objects and the fingers must clear.
name: can_ball_movable_tray
objects:
  - {name: can, shape: cylinder, size: [0.03, 0.1], position: [0.45, -0.2, 0.05]}
  - {name: ball, shape: sphere, size: [0.025], position: [0.6, -0.15, 0.025]}
  - {name: tray, shape: tray, size: [0.22, 0.18, 0.03], position: [0.55, 0.15, 0.015]}
goal: [[can, tray], [ball, tray]]
