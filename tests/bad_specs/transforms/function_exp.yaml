# exp, which is not one of the functions allowed
# expect: unknown_function at 10:55: unknown function 'exp'
kingen: 1
name: arm
parameters:
  len: 0.5
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tz(exp(len))" }    # <-
