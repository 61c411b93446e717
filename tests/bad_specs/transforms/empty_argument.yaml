# Tz with an empty argument
# expect: empty_expression at 10:55: empty expression
kingen: 1
name: arm
parameters:
  len: 0.5
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tz()" }    # <-
