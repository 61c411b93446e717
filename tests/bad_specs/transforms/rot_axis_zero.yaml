# a Rot axis of zeros
# expect: zero_axis at 10:52: the axis of Rot is zero at the parameters' defaults
kingen: 1
name: arm
parameters:
  len: 0.5
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Tz(1) Rot(0, 0, 0, q)" }    # <-
