# q^2
# expect: nonaffine_joint at 8:46: joint 'q' enters non-affinely in frame 'link' (as q^2)
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q^2)" }    # <-
