# an unknown component
# expect: unknown_component at 12:49: unknown component 'w' (expected x, y, z, rx, ry or rz)
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: a, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: tip, frame: a, at: [1, 0, 0] }
loops:
  - { name: c, frame: a, to: world, constrain: [w] }    # <-
