kingen: 1
name: euler_zyz
description: Euler angles z-y'-z'' as a product of elementary rotations (lecture, eq. 2.17)
joints:
  - { name: phi,   type: revolute }
  - { name: theta, type: revolute }
  - { name: psi,   type: revolute }
frames:
  - { name: body, parent: world, transform: "Rz(phi) Ry(theta) Rz(psi)" }
outputs:
  - { jacobian: body }
  - { orientation: body, as: zyz }          # Loesung 2.2: the angles back from R
  - { ik: body }                            # the angles back from H in closed form, every branch
