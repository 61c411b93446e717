# limits that are not a pair
# expect: limits_not_a_pair at 6:40: 'limits' of joint 'q' must be a list [lower, upper]
kingen: 1
name: arm
joints:
  - { name: q, type: revolute, limits: [1] }    # <-
