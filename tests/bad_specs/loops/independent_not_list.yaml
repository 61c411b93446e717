# 'independent' that is not a list
# expect: not_a_list at 13:14: 'independent' must be a list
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
independent: q    # <-
