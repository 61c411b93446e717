# two frames of one name
# expect: duplicate_name at 9:13: duplicate frame name 'link' (already declared at line 8)
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
  - { name: link, parent: world }    # <-
