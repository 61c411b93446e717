# a revolute joint in a translation
# expect: joint_against_type at 8:52: revolute joint 'q' is used in a translation of frame 'link'
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tx(q)" }    # <-
