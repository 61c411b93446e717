# two points of one name
# expect: duplicate_name at 10:13: duplicate point name 'tip' (already declared at line 9)
kingen: 1
name: arm
joints: []
frames:
  - { name: link, parent: world }
points:
  - { name: tip, frame: link, at: [0, 0, 1] }
  - { name: tip, frame: link, at: [0, 0, 2] }    # <-
