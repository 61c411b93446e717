# an unknown convention
# expect: unknown_convention at 8:15: DH convention must be 'standard' or 'modified', not 'craig'
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: craig    # <-
  rows:
    - { joint: q, frame: link }
