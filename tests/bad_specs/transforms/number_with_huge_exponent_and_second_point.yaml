# a 20-digit exponent with a second point (it hung GiNaC's own reader)
# expect: malformed_number at 10:55: '1e-99999999999999999999.99' is not a number
kingen: 1
name: arm
parameters:
  len: 0.5
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tz(1e-99999999999999999999.99)" }    # <-
