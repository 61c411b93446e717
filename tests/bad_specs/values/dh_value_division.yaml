# a DH value that divides by zero
# expect: divides_by_zero at 12:22: '1/a1' divides by zero at the parameters' defaults
kingen: 1
name: arm
parameters:
  a1: 0
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q, a: 1/a1 }    # <-
