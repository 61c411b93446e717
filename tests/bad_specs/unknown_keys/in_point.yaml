# an unknown key in a point
# expect: unknown_key at 10:31: unknown key 'pos' in a point (expected one of: name, frame, at)
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
points:
  - { name: tip, frame: link, pos: [0, 0, 1] }    # <-
