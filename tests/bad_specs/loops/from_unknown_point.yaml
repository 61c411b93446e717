# a loop from an unknown point
# expect: loop_unknown_end at 12:23: loop 'c' names unknown point 'nib'
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: a, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: tip, frame: a, at: [1, 0, 0] }
loops:
  - { name: c, point: nib, to: world, constrain: [x] }    # <-
