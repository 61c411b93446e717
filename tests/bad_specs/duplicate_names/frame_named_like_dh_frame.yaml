# a frame named like a DH row's frame
# expect: duplicate_name at 12:13: duplicate frame name 'link' (already declared at line 10)
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q, frame: link }
frames:
  - { name: link, parent: world }    # <-
