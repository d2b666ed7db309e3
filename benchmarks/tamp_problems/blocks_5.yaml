# Five 4.5 cm blocks into a fixed 16 x 16 cm region (room for 3 x 3 of them).
version: 1
name: blocks_5
instruction: "put the five blocks in the square"
objects:
  - {name: square, shape: box, size: [0.16, 0.16, 0.01], position: [0.55, 0.0, 0.005], movable: false,
     colour: [0.9, 0.9, 0.9], category: region}
  - {name: block0, shape: box, size: [0.045, 0.045, 0.045], position: [0.4, -0.2, 0.0225], yaw: 0.3,
     colour: [0.85, 0.1, 0.1], category: block, mass: 0.06}
  - {name: block1, shape: box, size: [0.045, 0.045, 0.045], position: [0.55, -0.25, 0.0225], yaw: -0.5,
     colour: [0.1, 0.7, 0.2], category: block, mass: 0.06}
  - {name: block2, shape: box, size: [0.045, 0.045, 0.045], position: [0.68, -0.18, 0.0225], yaw: 0.1,
     colour: [0.1, 0.2, 0.85], category: block, mass: 0.06}
  - {name: block3, shape: box, size: [0.045, 0.045, 0.045], position: [0.42, 0.22, 0.0225], yaw: 0.8,
     colour: [0.9, 0.8, 0.1], category: block, mass: 0.06}
  - {name: block4, shape: box, size: [0.045, 0.045, 0.045], position: [0.66, 0.2, 0.0225], yaw: -0.2,
     colour: [0.7, 0.2, 0.8], category: block, mass: 0.06}
goal: [[block0, square], [block1, square], [block2, square], [block3, square], [block4, square]]
