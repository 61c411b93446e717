# a number with two decimal points
# expect: malformed_number at 10:55: '1.2.3' is not a number
kingen: 1
name: arm
parameters:
  len: 0.5
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tz(1.2.3)" }    # <-
