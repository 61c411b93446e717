# a parameter defined by an unknown name
# expect: undefined_symbol at 6:10: undefined symbol 'b'
kingen: 1
name: arm
parameters:
  a: 2 * b    # <-
joints: []
