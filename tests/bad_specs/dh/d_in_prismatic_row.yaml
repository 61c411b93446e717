# 'd' in a prismatic row
# expect: driven_row_value at 10:35: a prismatic row's d is its joint plus 'offset'; remove 'd'
kingen: 1
name: arm
joints:
  - { name: s, type: prismatic }
dh:
  convention: modified
  rows:
    - { joint: s, frame: link, d: 0.1 }    # <-
