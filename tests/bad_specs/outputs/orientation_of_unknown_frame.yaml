# the orientation of an unknown frame
# expect: orientation_of_unknown_frame at 12:20: orientation of unknown or fixed frame 'hand'
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: tip, frame: link, at: [1, 0, 0] }
outputs:
  - { orientation: hand, as: zyz }    # <-
