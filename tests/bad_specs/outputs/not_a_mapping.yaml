# an output that is not a mapping
# expect: not_a_mapping at 12:5: an output must be a mapping of keys to values
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: tip, frame: link, at: [1, 0, 0] }
outputs:
  - link    # <-
