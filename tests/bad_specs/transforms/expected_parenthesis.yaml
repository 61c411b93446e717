# Tz without its arguments
# expect: expected_parenthesis at 10:54: expected '(' after 'Tz'
kingen: 1
name: arm
parameters:
  len: 0.5
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tz" }    # <-
