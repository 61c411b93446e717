# an unknown independent joint
# expect: independent_unknown_joint at 13:15: 'independent' names unknown joint 'r'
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
independent: [r]    # <-
