# Rz(k*q) with k: 0
# expect: vanishing_joint at 11:55: joint 'q' drops out of 'k*q' at the parameters' defaults: its coefficient is zero
kingen: 1
name: arm
parameters:
  l: 1.0
  k: 0
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Rz(k*q)" }    # <-
