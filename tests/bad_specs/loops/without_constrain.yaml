# a loop without 'constrain'
# expect: missing_constrain at 12:5: loop 'c' needs 'constrain' (a list of x, y, z, rx, ry, rz)
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: a, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: tip, frame: a, at: [1, 0, 0] }
loops:
  - { name: c, frame: a, to: world }    # <-
