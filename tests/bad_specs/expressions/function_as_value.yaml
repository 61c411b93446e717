# a function name used as a value
# expect: function_as_value at 6:6: 'sin' is a function; write sin(x)
kingen: 1
name: arm
parameters:
  a: sin    # <-
joints: []
