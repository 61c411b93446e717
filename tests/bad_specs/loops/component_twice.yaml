# a component constrained twice
# expect: component_twice at 12:52: component 'x' is constrained twice
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: a, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: tip, frame: a, at: [1, 0, 0] }
loops:
  - { name: c, frame: a, to: world, constrain: [x, x] }    # <-
