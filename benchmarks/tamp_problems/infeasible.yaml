# No solution: the 20 cm plank is longer than the diagonal (14.1 cm) of either 10 x 10 cm region, so it
# fits on neither in any orientation. It is graspable (5 cm across): only the placement is impossible.
version: 1
name: infeasible
instruction: "put the plank on region a"
objects:
  - {name: plank, shape: box, size: [0.2, 0.05, 0.04], position: [0.5, -0.2, 0.02],
     colour: [0.6, 0.4, 0.2], category: plank, mass: 0.1}
  - {name: region_a, shape: box, size: [0.1, 0.1, 0.01], position: [0.5, 0.15, 0.005], movable: false,
     colour: [0.9, 0.9, 0.9], category: region}
  - {name: region_b, shape: box, size: [0.1, 0.1, 0.01], position: [0.65, 0.0, 0.005], movable: false,
     colour: [0.9, 0.9, 0.9], category: region}
goal: [[plank, region_a]]
