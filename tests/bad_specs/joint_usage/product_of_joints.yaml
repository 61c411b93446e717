# q1*q2
# expect: nonaffine_joint at 9:53: joint 'q1' enters non-affinely in frame 'link' (as q1*q2)
kingen: 1
name: arm
joints:
  - { name: q1, type: revolute }
  - { name: q2, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q2) Rz(q1*q2)" }    # <-
