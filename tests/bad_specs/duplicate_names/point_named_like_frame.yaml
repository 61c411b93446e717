# a point named like a frame
# expect: duplicate_name at 9:13: duplicate frame or point name 'tip' (already declared at line 7)
kingen: 1
name: arm
joints: [{ name: q, type: revolute }]
frames:
  - { name: tip, parent: world, transform: "Rz(q)" }
points:
  - { name: tip, frame: tip, at: [1, 0, 0] }    # <-
