# the Jacobian of world
# expect: jacobian_of_world at 12:17: the Jacobian of 'world' is zero; name a moving frame
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: tip, frame: link, at: [1, 0, 0] }
outputs:
  - { jacobian: world }    # <-
