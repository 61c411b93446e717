# l/0: a literal division by zero
# expect: divides_by_zero_literally at 11:55: 'l/0' divides by zero
kingen: 1
name: arm
parameters:
  l: 1.0
  k: 0
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tz(l/0)" }    # <-
