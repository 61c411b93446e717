# a point coordinate that divides by zero
# expect: divides_by_zero at 11:43: '1/(k - 1)' divides by zero at the parameters' defaults
kingen: 1
name: arm
parameters:
  k: 1
joints: []
frames:
  - { name: link, parent: world }
points:
  - { name: tip, frame: link, at: [0, 0, "1/(k - 1)"] }    # <-
