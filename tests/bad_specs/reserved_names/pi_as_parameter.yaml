# 'pi' as a parameter
# expect: reserved_name at 6:3: parameter 'pi' is a reserved name in expressions
kingen: 1
name: arm
parameters:
  pi: 3.14    # <-
joints: []
