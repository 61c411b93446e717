# a loop to an unknown frame
# expect: loop_unknown_end at 12:30: loop 'c' names unknown frame 'b'
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: a, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: tip, frame: a, at: [1, 0, 0] }
loops:
  - { name: c, frame: a, to: b, constrain: [x] }    # <-
