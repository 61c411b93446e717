# an undefined symbol in the second argument of T
# expect: undefined_symbol at 10:57: undefined symbol 'len2'
kingen: 1
name: arm
parameters:
  len: 0.5
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) T(0, len2, 0)" }    # <-
