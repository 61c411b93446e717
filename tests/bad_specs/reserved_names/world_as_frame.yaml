# 'world' as a frame
# expect: world_frame_name at 7:13: 'world' is the implicit root frame; choose another name
kingen: 1
name: arm
joints: []
frames:
  - { name: world, parent: world }    # <-
