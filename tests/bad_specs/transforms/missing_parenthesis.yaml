# Tz without its closing parenthesis
# expect: missing_parenthesis at 10:52: missing ')' after the arguments of 'Tz'
kingen: 1
name: arm
parameters:
  len: 0.5
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tz(len" }    # <-
