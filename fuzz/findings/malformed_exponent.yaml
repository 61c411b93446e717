kingen: 1
name: x
parameters:
  b: 1e-999999999999999999.99
