# an operator between elementary transforms
# expect: expected_transform_name at 10:52: expected an elementary transform name, found '+'
kingen: 1
name: arm
parameters:
  len: 0.5
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) + Tz(len)" }    # <-
