# 'at' with two coordinates
# expect: at_not_a_triple at 9:35: 'at' of point 'tip' must be a list [x, y, z]
kingen: 1
name: arm
joints: []
frames:
  - { name: link, parent: world }
points:
  - { name: tip, frame: link, at: [0, 1] }    # <-
