# Stack three blocks, b0 on b1 on b2 on the table. The goal names every level, so the order is forced:
# b1 goes onto b2 before b0 goes onto b1, and b2 stays on the table.
version: 1
name: stack_3
instruction: "stack the red block on the green one and the green one on the blue one"
objects:
  - {name: b0, shape: box, size: [0.045, 0.045, 0.045], position: [0.45, -0.2, 0.0225], yaw: 0.2,
     colour: [0.85, 0.1, 0.1], category: block, mass: 0.06}
  - {name: b1, shape: box, size: [0.045, 0.045, 0.045], position: [0.6, -0.15, 0.0225], yaw: -0.3,
     colour: [0.1, 0.7, 0.2], category: block, mass: 0.06}
  - {name: b2, shape: box, size: [0.05, 0.05, 0.05], position: [0.55, 0.15, 0.025],
     colour: [0.1, 0.2, 0.85], category: block, mass: 0.06}
goal: [[b0, b1], [b1, b2], [b2, table]]
