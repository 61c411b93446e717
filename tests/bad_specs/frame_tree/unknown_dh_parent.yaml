# an unknown DH parent
# expect: unknown_parent at 9:11: unknown parent frame 'base' of frame 'link'
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  parent: base    # <-
  rows:
    - { joint: q, frame: link }
