# a literal 0^0
# expect: zero_to_the_zero at 11:55: '0^0' is 0^0
kingen: 1
name: arm
parameters:
  l: 1.0
  k: 0
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tz(0^0)" }    # <-
