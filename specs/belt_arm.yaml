kingen: 1
name: belt_arm
description: Planar arm whose elbow motor sits in the base and drives the forearm by a belt, so the forearm's absolute angle is q2 (q1 enters two transforms)
parameters:
  l1: 0.5
  l2: 0.4
joints:
  - { name: q1, type: revolute }
  - { name: q2, type: revolute }
frames:
  - { name: upper, parent: world, transform: "Rz(q1)" }
  - { name: fore,  parent: upper, transform: "Tx(l1) Rz(q2 - q1)" }   # the belt undoes the shoulder rotation
  - { name: hand,  parent: fore,  transform: "Tx(l2) Rot(1, 1, 0, deg(30))" }
