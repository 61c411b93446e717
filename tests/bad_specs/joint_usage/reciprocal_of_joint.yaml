# 1/q, which divides by zero only at q = 0
# expect: nonaffine_joint at 8:52: joint 'q' enters non-affinely in frame 'link' (as 1/q)
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Rz(1/q)" }    # <-
