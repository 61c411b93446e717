kingen: 1
name: parallelogram
description: Parallelogram arm, a closed chain of four revolute joints with 2 degrees of freedom (lecture, Aufgabe 2.5)
parameters:
  l1: 1.0
  l2: 0.6
joints:
  - { name: phi1, type: revolute }
  - { name: phi2, type: revolute }
  - { name: phi3, type: revolute }
  - { name: phi4, type: revolute }
frames:
  - { name: G1, parent: world, transform: "Rz(phi1) Tx(l1)" }
  - { name: G2, parent: G1,    transform: "Rz(phi2) Tx(l2)" }
  - { name: G3, parent: G2,    transform: "Rz(phi3) Tx(l1)" }
  - { name: G4, parent: G3,    transform: "Rz(phi4) Tx(l2)" }
loops:
  - { name: closure, frame: G4, to: world, constrain: [x, y] }   # p_0^{G,4} = 0
independent: [phi1, phi3]
