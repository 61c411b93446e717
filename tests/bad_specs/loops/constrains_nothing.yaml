# a loop that constrains nothing
# expect: loop_constrains_nothing at 12:5: loop 'c' constrains nothing
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: a, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: tip, frame: a, at: [1, 0, 0] }
loops:
  - { name: c, frame: a, to: world, constrain: [] }    # <-
