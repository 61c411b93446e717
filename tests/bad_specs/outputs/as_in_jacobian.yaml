# 'as' in a Jacobian output
# expect: as_without_orientation at 12:27: 'as' belongs to orientation outputs
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: tip, frame: link, at: [1, 0, 0] }
outputs:
  - { jacobian: link, as: zyz }    # <-
