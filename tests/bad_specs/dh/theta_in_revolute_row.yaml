# 'theta' in a revolute row
# expect: driven_row_value at 10:39: a revolute row's theta is its joint plus 'offset'; remove 'theta'
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q, frame: link, theta: 0.1 }    # <-
