# an exponent of -9223372036854775808 (a signed overflow in the decimal reader)
# expect: number_too_long at 11:55: the number '1e-9223372036854775808' is out of range
kingen: 1
name: arm
parameters:
  l: 1.0
  k: 0
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tz(1e-9223372036854775808)" }    # <-
