# an orientation output without 'as'
# expect: orientation_without_as at 12:5: an orientation output needs 'as' (e.g. as: zyz)
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: tip, frame: link, at: [1, 0, 0] }
outputs:
  - { orientation: link }    # <-
