# an unknown orientation parametrisation
# expect: unknown_orientation at 12:30: unknown orientation 'zyzz' (expected one of: xyx,
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: tip, frame: link, at: [1, 0, 0] }
outputs:
  - { orientation: link, as: zyzz }    # <-
