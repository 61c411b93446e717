# Rz(q1 + sqrt(-1))
# expect: not_real at 8:49: 'q1 + sqrt(-1)' is q1 + I at the parameters' defaults, not a real number
kingen: 1
name: arm
joints:
  - { name: q1, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q1 + sqrt(-1))" }    # <-
