# deg with a blank argument
# expect: function_arity at 10:55: 'deg' takes one argument: write deg(x)
kingen: 1
name: arm
parameters:
  len: 0.5
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tz(deg( ))" }    # <-
