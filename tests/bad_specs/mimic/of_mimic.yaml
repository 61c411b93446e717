# a mimic of a mimic
# expect: mimic_of_unknown_joint at 9:27: mimic joint 'third' follows 'right', which is not a joint declared in 'joints'
kingen: 1
name: gripper
joints:
  - { name: left, type: prismatic }
mimic:
  - { name: right, joint: left }
  - { name: third, joint: right }    # <-
frames:
  - { name: left_finger, parent: world, transform: "Ty(left)" }
  - { name: right_finger, parent: world, transform: "Ty(right + third)" }
