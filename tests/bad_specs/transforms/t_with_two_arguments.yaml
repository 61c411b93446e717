# T with 2 arguments
# expect: wrong_arity at 10:52: T takes 3 arguments, got 2
kingen: 1
name: arm
parameters:
  len: 0.5
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) T(1, 2)" }    # <-
