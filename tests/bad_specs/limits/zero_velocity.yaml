# a velocity limit of zero
# expect: nonpositive_velocity at 6:42: the velocity limit of joint 'q' must be positive
kingen: 1
name: arm
joints:
  - { name: q, type: revolute, velocity: 0 }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
