# Tx(sqrt(-1))
# expect: not_real at 11:55: 'sqrt(-1)' is I at the parameters' defaults, not a real number
kingen: 1
name: arm
parameters:
  l: 1.0
  k: 0
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tx(sqrt(-1))" }    # <-
