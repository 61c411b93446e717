# a parameter defined by another parameter
# expect: undefined_symbol at 7:10: undefined symbol 'a'
kingen: 1
name: arm
parameters:
  a: 1
  b: 2 * a    # <-
joints: []
