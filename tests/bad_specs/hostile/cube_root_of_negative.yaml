# (-8)^(1/3)
# expect: not_real at 11:55: '(-8)^(1/3)' is 1.0+1.7320508075688772935*I at the parameters' defaults, not a real number
kingen: 1
name: arm
parameters:
  l: 1.0
  k: 0
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tx((-8)^(1/3))" }    # <-
