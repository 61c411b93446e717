# a loop of a chain without joints
# expect: loop_without_joints at 9:13: a loop needs joints to close; this chain has none
kingen: 1
name: arm
joints: []
frames:
  - { name: a, parent: world, transform: "Tx(1)" }
loops:
  - { name: c, frame: a, to: world, constrain: [x] }    # <-
