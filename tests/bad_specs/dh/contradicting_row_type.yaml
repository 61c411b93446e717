# a row type contradicting the joint
# expect: contradicting_row_type at 10:25: row type 'prismatic' contradicts joint 'q', declared revolute
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q, type: prismatic, frame: link }    # <-
