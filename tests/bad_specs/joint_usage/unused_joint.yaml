# a joint declared but unused
# expect: unused_joint at 7:13: joint 'r' is declared but never used
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
  - { name: r, type: revolute }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
