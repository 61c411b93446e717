# a complex parameter
# expect: not_real at 6:6: 'sqrt(-1)' is I at the parameters' defaults, not a real number
kingen: 1
name: arm
parameters:
  a: sqrt(-1)    # <-
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tz(a)" }
