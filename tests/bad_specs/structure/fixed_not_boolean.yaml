# 'fixed' that is not true or false
# expect: not_a_boolean at 6:25: 'fixed' of parameter 'a' must be true or false
kingen: 1
name: arm
parameters:
  a: { value: 1, fixed: yes }    # <-
joints: []
