# a joint that is not declared
# expect: undeclared_joint at 10:16: joint 'q9' is not declared in 'joints'
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q9, frame: link }    # <-
