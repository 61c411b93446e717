# a point at sqrt(-1)
# expect: not_real at 9:43: 'sqrt(-1)' is I at the parameters' defaults, not a real number
kingen: 1
name: arm
joints: []
frames:
  - { name: link, parent: world }
points:
  - { name: tip, frame: link, at: [0, 0, "sqrt(-1)"] }    # <-
