# 1e999999999999 (it threw std::bad_alloc, without a location)
# expect: number_too_long at 11:55: the number '1e999999999999' is out of range: at most 1000 digits and a decimal exponent within +-1000
kingen: 1
name: arm
parameters:
  l: 1.0
  k: 0
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tz(1e999999999999)" }    # <-
