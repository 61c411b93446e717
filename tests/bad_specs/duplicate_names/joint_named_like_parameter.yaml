# a joint named like a parameter
# expect: duplicate_name at 8:13: duplicate parameter or joint name 'q' (already declared at line 6)
kingen: 1
name: arm
parameters:
  q: 1.0
joints:
  - { name: q, type: revolute }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
