# The target block is boxed in on three sides by movable blocks 4 mm away, taller than it: no finger fits
# beside it across y (both sides blocked) or across x (the far side blocked), so box_far must be moved first.
# Each obstacle can itself be grasped across its free sides.
version: 1
name: blocked_grasp
instruction: "put the red block on the pad"
objects:
  - {name: target, shape: box, size: [0.04, 0.04, 0.05], position: [0.5, 0.0, 0.025],
     colour: [0.85, 0.1, 0.1], category: block, mass: 0.06}
  - {name: box_far, shape: box, size: [0.04, 0.04, 0.06], position: [0.544, 0.0, 0.03],
     colour: [0.5, 0.5, 0.55], category: block, mass: 0.08}
  - {name: box_left, shape: box, size: [0.04, 0.04, 0.06], position: [0.5, 0.044, 0.03],
     colour: [0.5, 0.5, 0.55], category: block, mass: 0.08}
  - {name: box_right, shape: box, size: [0.04, 0.04, 0.06], position: [0.5, -0.044, 0.03],
     colour: [0.5, 0.5, 0.55], category: block, mass: 0.08}
  - {name: pad, shape: box, size: [0.1, 0.1, 0.01], position: [0.45, -0.25, 0.005], movable: false,
     colour: [0.9, 0.9, 0.9], category: region}
goal: [[target, pad]]
