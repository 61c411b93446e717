# 2^(2^64) (it took 60 s and 900 MB, then was killed)
# expect: power_too_large at 11:55: '2^(2^64)' is too large to compute exactly (a power of more than 100000 bits)
kingen: 1
name: arm
parameters:
  l: 1.0
  k: 0
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tz(2^(2^64))" }    # <-
