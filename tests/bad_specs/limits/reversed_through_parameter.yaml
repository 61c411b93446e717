# lower > upper through a parameter
# expect: reversed_limits at 8:42: the lower limit of joint 's' exceeds its upper limit
kingen: 1
name: arm
parameters:
  stroke: 0.5
joints:
  - { name: s, type: prismatic, limits: [stroke, 0.2] }    # <-
frames:
  - { name: link, parent: world, transform: "Tz(s)" }
