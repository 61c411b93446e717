# a point without 'at'
# expect: missing_key at 9:5: point 'tip' needs 'at'
kingen: 1
name: arm
joints: []
frames:
  - { name: link, parent: world }
points:
  - { name: tip, frame: link }    # <-
