kingen: 1
name: rotation_order
description: Rotations do not commute (lecture, Beispiel 2.2, eqs. 2.11 and 2.12)
joints:
  - { name: alpha, type: revolute }
  - { name: beta,  type: revolute }
frames:
  - { name: x_then_y, parent: world, transform: "Rx(alpha) Ry(beta)" }   # (2.11)
  - { name: y_then_x, parent: world, transform: "Ry(beta) Rx(alpha)" }   # (2.12)
