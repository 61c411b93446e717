# a joint limit that is not real
# expect: not_real at 8:44: 'sqrt(k - 2)' is I at the parameters' defaults, not a real number
kingen: 1
name: arm
parameters:
  k: 1
joints:
  - { name: q, type: revolute, limits: [0, sqrt(k - 2)] }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
