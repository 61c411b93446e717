# an expression that ends in an operator
# expect: cannot_parse at 10:55: cannot parse expression 'len +'
kingen: 1
name: arm
parameters:
  len: 0.5
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tz(len +)" }    # <-
