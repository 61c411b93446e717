kingen: 1
name: snake
description: A 20-module snake arm, pitch and yaw joints in turn; its deep frames' pose kernels start from their parents'
parameters:
  l: 0.06     # module length
joints:
  - { name: q1, type: revolute, limits: [-1.57, 1.57] }
  - { name: q2, type: revolute, limits: [-1.57, 1.57] }
  - { name: q3, type: revolute, limits: [-1.57, 1.57] }
  - { name: q4, type: revolute, limits: [-1.57, 1.57] }
  - { name: q5, type: revolute, limits: [-1.57, 1.57] }
  - { name: q6, type: revolute, limits: [-1.57, 1.57] }
  - { name: q7, type: revolute, limits: [-1.57, 1.57] }
  - { name: q8, type: revolute, limits: [-1.57, 1.57] }
  - { name: q9, type: revolute, limits: [-1.57, 1.57] }
  - { name: q10, type: revolute, limits: [-1.57, 1.57] }
  - { name: q11, type: revolute, limits: [-1.57, 1.57] }
  - { name: q12, type: revolute, limits: [-1.57, 1.57] }
  - { name: q13, type: revolute, limits: [-1.57, 1.57] }
  - { name: q14, type: revolute, limits: [-1.57, 1.57] }
  - { name: q15, type: revolute, limits: [-1.57, 1.57] }
  - { name: q16, type: revolute, limits: [-1.57, 1.57] }
  - { name: q17, type: revolute, limits: [-1.57, 1.57] }
  - { name: q18, type: revolute, limits: [-1.57, 1.57] }
  - { name: q19, type: revolute, limits: [-1.57, 1.57] }
  - { name: q20, type: revolute, limits: [-1.57, 1.57] }
frames:
  - { name: m1, parent: world, transform: "Ry(q1) Tx(l)" }
  - { name: m2, parent: m1, transform: "Rz(q2) Tx(l)" }
  - { name: m3, parent: m2, transform: "Ry(q3) Tx(l)" }
  - { name: m4, parent: m3, transform: "Rz(q4) Tx(l)" }
  - { name: m5, parent: m4, transform: "Ry(q5) Tx(l)" }
  - { name: m6, parent: m5, transform: "Rz(q6) Tx(l)" }
  - { name: m7, parent: m6, transform: "Ry(q7) Tx(l)" }
  - { name: m8, parent: m7, transform: "Rz(q8) Tx(l)" }
  - { name: m9, parent: m8, transform: "Ry(q9) Tx(l)" }
  - { name: m10, parent: m9, transform: "Rz(q10) Tx(l)" }
  - { name: m11, parent: m10, transform: "Ry(q11) Tx(l)" }
  - { name: m12, parent: m11, transform: "Rz(q12) Tx(l)" }
  - { name: m13, parent: m12, transform: "Ry(q13) Tx(l)" }
  - { name: m14, parent: m13, transform: "Rz(q14) Tx(l)" }
  - { name: m15, parent: m14, transform: "Ry(q15) Tx(l)" }
  - { name: m16, parent: m15, transform: "Rz(q16) Tx(l)" }
  - { name: m17, parent: m16, transform: "Ry(q17) Tx(l)" }
  - { name: m18, parent: m17, transform: "Rz(q18) Tx(l)" }
  - { name: m19, parent: m18, transform: "Ry(q19) Tx(l)" }
  - { name: m20, parent: m19, transform: "Rz(q20) Tx(l)" }
  - { name: head, parent: m20, transform: "Tx(0.04) Rx(pi/2)" }
points:
  - { name: camera, frame: head, at: [0.01, 0, 0.02] }
