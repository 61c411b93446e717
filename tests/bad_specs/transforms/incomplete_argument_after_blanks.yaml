# an incomplete argument of T after two blanks: at its first character
# expect: cannot_parse at 10:58: cannot parse expression 'len +'
kingen: 1
name: arm
parameters:
  len: 0.5
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) T(0,  len +, 0)" }    # <-
