# The 7 x 7 cm pad holds another block (not in the goal); two 4.5 cm blocks do not fit on it side by side,
# so the occupant must be moved off before the red block goes on.
version: 1
name: occupied_region
instruction: "put the red block on the pad"
objects:
  - {name: pad, shape: box, size: [0.07, 0.07, 0.01], position: [0.55, 0.15, 0.005], movable: false,
     colour: [0.9, 0.9, 0.9], category: region}
  - {name: occupant, shape: box, size: [0.045, 0.045, 0.045], position: [0.55, 0.15, 0.0325],
     colour: [0.1, 0.2, 0.85], category: block, mass: 0.06}
  - {name: block, shape: box, size: [0.045, 0.045, 0.045], position: [0.5, -0.15, 0.0225], yaw: 0.3,
     colour: [0.85, 0.1, 0.1], category: block, mass: 0.06}
goal: [[block, pad]]
