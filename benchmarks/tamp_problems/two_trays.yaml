# "Serve the crackers on each tray": two cracker boxes onto two fixed trays, a soup can standing by.
version: 1
name: two_trays
instruction: "serve the crackers on each tray"
objects:
  - {name: crackers_0, shape: box, size: [0.05, 0.09, 0.07], position: [0.45, -0.2, 0.035], yaw: 0.3,
     colour: [0.85, 0.6, 0.15], category: cracker box, mass: 0.1}
  - {name: crackers_1, shape: box, size: [0.05, 0.09, 0.07], position: [0.62, -0.12, 0.035], yaw: -0.4,
     colour: [0.8, 0.2, 0.15], category: cracker box, mass: 0.1}
  - {name: can, shape: cylinder, size: [0.033, 0.1], position: [0.55, -0.28, 0.05], colour: [0.2, 0.4, 0.9],
     category: soup can, mass: 0.12}
  - {name: tray_0, shape: tray, size: [0.18, 0.14, 0.02], position: [0.42, 0.2, 0.01], movable: false}
  - {name: tray_1, shape: tray, size: [0.18, 0.14, 0.02], position: [0.65, 0.2, 0.01], movable: false}
goal: [[crackers_0, tray_0], [crackers_1, tray_1]]
