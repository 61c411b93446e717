# the Jacobian of an unknown frame
# expect: jacobian_of_unknown at 12:17: Jacobian of unknown frame or point 'hand'
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: tip, frame: link, at: [1, 0, 0] }
outputs:
  - { jacobian: hand }    # <-
