# Rz with 2 arguments
# expect: wrong_arity at 10:46: Rz takes 1 argument, got 2
kingen: 1
name: arm
parameters:
  len: 0.5
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q, 1)" }    # <-
