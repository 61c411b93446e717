# an unknown key in a DH table
# expect: unknown_key at 9:3: unknown key 'base' in 'dh'
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  base: world    # <-
  rows:
    - { joint: q, frame: link }
