# a mimic named like a joint
# expect: duplicate_name at 8:13: duplicate parameter or joint name 'left' (already declared at line 6)
kingen: 1
name: gripper
joints:
  - { name: left, type: prismatic }
mimic:
  - { name: left, joint: left }    # <-
frames:
  - { name: left_finger, parent: world, transform: "Ty(left)" }
