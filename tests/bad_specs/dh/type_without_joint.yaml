# 'type' without a joint
# expect: row_key_needs_joint at 9:28: 'type' needs a 'joint' in the same row
kingen: 1
name: arm
joints: []
dh:
  convention: standard
  rows:
    - { frame: link, type: revolute }    # <-
