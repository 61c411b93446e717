# limits [sqrt(-1), 1]
# expect: not_real at 6:41: 'sqrt(-1)' is I at the parameters' defaults, not a real number
kingen: 1
name: arm
joints:
  - { name: q, type: revolute, limits: [sqrt(-1), 1] }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
