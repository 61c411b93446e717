# an independent joint listed twice
# expect: independent_twice at 13:18: joint 'q' is listed twice in 'independent'
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: a, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: tip, frame: a, at: [1, 0, 0] }
loops:
  - { name: c, frame: a, to: world, constrain: [x] }
independent: [q, q]    # <-
