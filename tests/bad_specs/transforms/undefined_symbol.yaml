# an undefined symbol in Tz
# columns inside a transform count from the first character after the opening quote (column 46 here)
# expect: undefined_symbol at 11:55: undefined symbol 'len2'
kingen: 1
name: arm
parameters:
  len: 0.5
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tz(len2)" }    # <-
