# sin(q)
# expect: nonaffine_joint at 8:52: joint 'q' enters non-affinely in frame 'link' (as sin(q)); a joint may only appear as k*q + c
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Tz(1) Rz(sin(q))" }    # <-
