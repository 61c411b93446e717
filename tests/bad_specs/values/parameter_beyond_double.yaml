# a parameter beyond double
# expect: too_large at 6:6: '1e400' is 1.0E400 at the parameters' defaults, too large for a double
kingen: 1
name: arm
parameters:
  a: 1e400    # <-
joints: []
