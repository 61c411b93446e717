# a prismatic joint in a rotation
# expect: joint_against_type at 8:52: prismatic joint 'd' is used in a rotation of frame 'link'
kingen: 1
name: arm
joints:
  - { name: d, type: prismatic }
frames:
  - { name: link, parent: world, transform: "Tz(d) Rx(d)" }    # <-
