# Pack four 5 cm blocks into a fixed 16 x 16 cm square: 2 x 2 of them take 10 x 10 cm; the 6 cm left is about
# what the gripper's fingers need between the blocks as each is lowered in (a 12 cm square leaves them no room).
version: 1
name: pack_4
instruction: "put all the blocks in the square"
objects:
  - {name: square, shape: box, size: [0.16, 0.16, 0.01], position: [0.55, 0.0, 0.005], movable: false,
     colour: [0.9, 0.9, 0.9], category: region}
  - {name: block0, shape: box, size: [0.05, 0.05, 0.05], position: [0.42, -0.2, 0.025], yaw: 0.46,
     colour: [0.85, 0.1, 0.1], category: block, mass: 0.08}
  - {name: block1, shape: box, size: [0.05, 0.05, 0.05], position: [0.62, -0.22, 0.025], yaw: -0.2,
     colour: [0.1, 0.7, 0.2], category: block, mass: 0.08}
  - {name: block2, shape: box, size: [0.05, 0.05, 0.05], position: [0.42, 0.2, 0.025], yaw: 0.1,
     colour: [0.1, 0.2, 0.85], category: block, mass: 0.08}
  - {name: block3, shape: box, size: [0.05, 0.05, 0.05], position: [0.63, 0.2, 0.025], yaw: 0.7,
     colour: [0.9, 0.8, 0.1], category: block, mass: 0.08}
goal: [[block0, square], [block1, square], [block2, square], [block3, square]]
