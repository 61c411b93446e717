# a complex coefficient of a joint
# expect: not_real at 10:55: 'q*sqrt(k - 2)' is I*q at the parameters' defaults, not a real number
kingen: 1
name: arm
parameters:
  k: 1
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Tz(1) Rz(q*sqrt(k - 2))" }    # <-
