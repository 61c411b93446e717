# a Jacobian of a chain without joints
# expect: jacobian_without_joints at 9:17: a Jacobian needs joints; this chain has none
kingen: 1
name: arm
joints: []
frames:
  - { name: link, parent: world, transform: "Tx(1)" }
outputs:
  - { jacobian: link }    # <-
