kingen: 1
name: rpy
description: Roll-pitch-yaw angles about the fixed axes x0, y0, z0 (lecture, eq. 2.19)
joints:
  - { name: phi,   type: revolute }   # about z0
  - { name: theta, type: revolute }   # about y0
  - { name: psi,   type: revolute }   # about x0
frames:
  # RPY(r, p, y) = Rz(y) Ry(p) Rx(r): the lecture's R = Rz(phi) Ry(theta) Rx(psi)
  - { name: body, parent: world, transform: "RPY(psi, theta, phi)" }
outputs:
  - { jacobian: body }
  - { orientation: body, as: rpy }          # Loesung 2.3, as (about x, about y, about z)
  - { ik: body }                            # the angles back from H in closed form, every branch
