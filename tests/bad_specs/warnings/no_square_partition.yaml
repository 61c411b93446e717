# no dependent joint for one constraint
# expect: no_square_partition at 13:15: 2 independent joints leave 0 dependent ones for 1 constraints; no square partition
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
independent: [q1, q2]    # <-
