# an unknown key in a DH row
# expect: unknown_key at 10:32: unknown key 'alfa' in a DH row
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q, frame: link, alfa: 0 }    # <-
