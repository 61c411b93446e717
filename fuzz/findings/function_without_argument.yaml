kingen: 1
name: angles
parameters:
  a: deg()
