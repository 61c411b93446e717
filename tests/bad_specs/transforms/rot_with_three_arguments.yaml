# Rot with 3 arguments
# expect: wrong_arity at 10:52: Rot takes 4 arguments, got 3
kingen: 1
name: arm
parameters:
  len: 0.5
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Rot(0, 0, 1)" }    # <-
