# a joint in a point coordinate
# expect: point_on_joint at 10:39: a point's coordinates may not depend on joint 'q'; move the point with a frame instead
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
points:
  - { name: tip, frame: link, at: [0, q, 0] }    # <-
