# an unknown joint type
# expect: unknown_joint_type at 6:22: joint type must be 'revolute' or 'prismatic', not 'rotary'
kingen: 1
name: arm
joints:
  - { name: q, type: rotary }    # <-
