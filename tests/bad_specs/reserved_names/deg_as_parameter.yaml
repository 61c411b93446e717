# 'deg' as a parameter
# expect: reserved_name at 6:3: parameter 'deg' is a reserved name in expressions
kingen: 1
name: arm
parameters:
  deg: 1    # <-
joints: []
