# Serve the crackers: one cracker box onto each tray. A problem-file scenario (planning.tamp.problem): its
# scene is fixed, so `tiptop-warp run crackers_on_trays --seed N` runs the same scene for every N.
version: 1
name: crackers_on_trays
robot: franka_panda
instruction: "put a box of crackers on each tray"
objects:
  - {name: crackers_a, shape: box, size: [0.05, 0.09, 0.07], position: [0.45, -0.18, 0.035], yaw: 0.3,
     colour: [0.85, 0.6, 0.15], category: cracker box, mass: 0.1, texture: checker}
  - {name: crackers_b, shape: box, size: [0.05, 0.09, 0.07], position: [0.62, -0.12, 0.035], yaw: -0.4,
     colour: [0.8, 0.2, 0.15], category: cracker box, mass: 0.1, texture: checker}
  - {name: tray_left, shape: tray, size: [0.18, 0.14, 0.02], position: [0.42, 0.2, 0.01], movable: false,
     colour: [0.3, 0.3, 0.3]}
  - {name: tray_right, shape: tray, size: [0.18, 0.14, 0.02], position: [0.65, 0.2, 0.01], movable: false,
     colour: [0.25, 0.3, 0.35]}
goal: [[crackers_a, tray_left], [crackers_b, tray_right]]
