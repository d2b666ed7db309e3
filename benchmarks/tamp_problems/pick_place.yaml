# One pick-and-place: the red block onto the tray (a fixed tray, the block turned on the table).
version: 1
name: pick_place
robot: franka_panda
instruction: "put the red block on the tray"
table: {size: [0.8, 1.0, 0.04], centre_xy: [0.6, 0.0], top_z: 0.0}
objects:
  - name: block
    shape: box
    size: [0.05, 0.05, 0.05]
    position: [0.5, -0.15, 0.025]
    yaw: 0.4
    colour: [0.85, 0.1, 0.1]
    category: block
    mass: 0.08
  - {name: tray, shape: tray, size: [0.2, 0.15, 0.02], position: [0.55, 0.2, 0.01], movable: false,
     colour: [0.3, 0.3, 0.3]}
goal: [[block, tray]]
