# a mimic of a joint not declared
# expect: mimic_of_unknown_joint at 8:27: mimic joint 'right' follows 'lft', which is not a joint declared in 'joints'
kingen: 1
name: gripper
joints:
  - { name: left, type: prismatic }
mimic:
  - { name: right, joint: lft, multiplier: -1 }    # <-
frames:
  - { name: left_finger, parent: world, transform: "Ty(left)" }
  - { name: right_finger, parent: world, transform: "Ty(right)" }
