# a parameter 1/0
# expect: divides_by_zero_literally at 6:6: '1/0' divides by zero
kingen: 1
name: arm
parameters:
  a: 1/0    # <-
joints: []
