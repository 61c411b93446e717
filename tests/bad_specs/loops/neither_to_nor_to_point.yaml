# a loop without 'to' or 'to_point'
# expect: exactly_one_key at 12:5: loop 'c' needs exactly one of 'to' and 'to_point'
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: a, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: tip, frame: a, at: [1, 0, 0] }
loops:
  - { name: c, frame: a, constrain: [x] }    # <-
