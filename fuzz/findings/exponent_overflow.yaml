kingen: 1
name: x
parameters:
  b: 1e-99999999999999999999
