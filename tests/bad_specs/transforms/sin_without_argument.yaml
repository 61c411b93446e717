# sin without an argument (it crashed GiNaC)
# expect: function_arity at 10:55: 'sin' takes one argument: write sin(x)
kingen: 1
name: arm
parameters:
  len: 0.5
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tz(sin())" }    # <-
