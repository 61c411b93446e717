# (l-1)^(l-1) with l: 1.0
# expect: zero_to_the_zero at 11:55: '(l-1)^(l-1)' is 0^0 at the parameters' defaults, which is undefined
kingen: 1
name: arm
parameters:
  l: 1.0
  k: 0
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tz((l-1)^(l-1))" }    # <-
