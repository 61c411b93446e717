# a point in an unknown frame
# expect: point_in_unknown_frame at 9:25: point 'tip' is in unknown frame 'hand'
kingen: 1
name: arm
joints: []
frames:
  - { name: link, parent: world }
points:
  - { name: tip, frame: hand, at: [0, 0, 1] }    # <-
