# lower > upper
# expect: reversed_limits at 6:41: the lower limit of joint 'q' exceeds its upper limit
kingen: 1
name: arm
joints:
  - { name: q, type: revolute, limits: [1, -1] }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
