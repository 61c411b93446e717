# a loop without a name
# expect: missing_key at 12:5: a loop needs 'name'
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: a, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: tip, frame: a, at: [1, 0, 0] }
loops:
  - { frame: a, to: world, constrain: [x] }    # <-
