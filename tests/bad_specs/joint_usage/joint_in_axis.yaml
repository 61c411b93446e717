# a joint in a rotation axis
# expect: joint_in_axis at 8:52: joint 'q' may not appear in a rotation axis
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Rot(1, q, 0, 1)" }    # <-
