# two loops of one name
# expect: duplicate_name at 13:13: duplicate loop name 'c' (already declared at line 12)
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
  - { name: c, frame: a, to: world, constrain: [y] }    # <-
