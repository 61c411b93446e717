# Tx(sqrt(k - 2)) with k: 1
# expect: not_real at 10:55: 'sqrt(k - 2)' is I at the parameters' defaults, not a real number
kingen: 1
name: arm
parameters:
  k: 1
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tx(sqrt(k - 2))" }    # <-
