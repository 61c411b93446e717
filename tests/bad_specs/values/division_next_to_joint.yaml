# a division by zero next to a joint, after leading blanks
# expect: divides_by_zero at 10:51: 'q + 1/(k - 1)' divides by zero at the parameters' defaults
kingen: 1
name: arm
parameters:
  k: 1
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(  q + 1/(k - 1))" }    # <-
