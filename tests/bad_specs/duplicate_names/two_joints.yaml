# two joints of one name
# expect: duplicate_name at 7:13: duplicate parameter or joint name 'q' (already declared at line 6)
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
  - { name: q, type: revolute }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
