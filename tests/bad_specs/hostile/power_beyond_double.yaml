# 2^100000
# expect: too_large at 11:55: '2^100000' is 9.9900209301438450794E30102 at the parameters' defaults, too large for a double
kingen: 1
name: arm
parameters:
  l: 1.0
  k: 0
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tz(2^100000)" }    # <-
