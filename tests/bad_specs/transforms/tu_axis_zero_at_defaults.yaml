# a Tu axis that is zero at the parameters' defaults
# expect: zero_axis at 10:52: the axis of Tu is zero at the parameters' defaults
kingen: 1
name: arm
parameters:
  len: 0.5
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tu(0, len - 0.5, 0, 1)" }    # <-
