# 'sin' as a joint
# expect: reserved_name at 6:13: joint 'sin' is a reserved name in expressions
kingen: 1
name: arm
joints:
  - { name: sin, type: revolute }    # <-
