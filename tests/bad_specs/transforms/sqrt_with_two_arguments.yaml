# sqrt with two arguments
# expect: function_arity at 10:55: 'sqrt' takes one argument: write sqrt(x)
kingen: 1
name: arm
parameters:
  len: 0.5
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tz(sqrt(len, 1))" }    # <-
