# a parameter 2^(2^64)
# expect: power_too_large at 6:6: '2^(2^64)' is too large to compute exactly
kingen: 1
name: arm
parameters:
  a: 2^(2^64)    # <-
joints: []
