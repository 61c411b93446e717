# 'world' as a DH frame
# expect: world_frame_name at 10:26: 'world' is the implicit root frame
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q, frame: world }    # <-
