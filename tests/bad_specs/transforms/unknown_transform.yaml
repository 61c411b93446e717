# an unknown elementary transform
# expect: unknown_transform at 10:52: unknown elementary transform 'Rw' (expected Rx, Ry, Rz, Tx, Ty, Tz, T, Rot, Tu, RPY, DH or MDH)
kingen: 1
name: arm
parameters:
  len: 0.5
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Rw(q)" }    # <-
