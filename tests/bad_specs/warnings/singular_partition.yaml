# a dependent joint that does not move the constraint
# expect: singular_partition at 13:15: the independent joints make Phi_q of the dependent ones singular at a regular configuration
kingen: 1
name: arm
joints:
  - { name: q1, type: revolute }
  - { name: q2, type: revolute }
frames:
  - { name: a, parent: world, transform: "Rz(q1) Tx(1)" }
  - { name: b, parent: a, transform: "Tx(1) Rz(q2)" }
loops:
  - { name: c, frame: b, to: world, constrain: [x] }
independent: [q1]    # <-
