# Tx(1/l1) with l1: 0 fixed
# expect: divides_by_zero at 10:55: '1/l1' divides by zero at the parameters' defaults
kingen: 1
name: arm
parameters:
  l1: { value: 0, fixed: true }
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tx(1/l1)" }    # <-
