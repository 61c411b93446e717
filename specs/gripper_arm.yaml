kingen: 1
name: gripper_arm
description: Two-link arm whose wrist slides along an oblique axis, with a parallel gripper; the right finger mimics the left
parameters:
  l1: 0.4
  l2: 0.3
joints:
  - { name: q1, type: revolute, limits: [-pi, pi], velocity: 2.0 }
  - { name: q2, type: revolute, limits: [-2.5, 2.5], velocity: 2.5 }
  - { name: slide, type: prismatic, limits: [0, 0.1], velocity: 0.2 }
  - { name: finger, type: prismatic, limits: [0, 0.04], velocity: 0.1 }
mimic:                             # not degrees of freedom: each is multiplier * joint + offset
  - { name: finger_right, joint: finger, multiplier: -1, offset: -0.002 }
frames:
  - { name: upper, parent: world, transform: "Rz(q1)" }
  - { name: fore, parent: upper, transform: "Tx(l1) Rz(q2)" }
  - { name: wrist, parent: fore, transform: "Tx(l2) Tu(1, 0, -1, slide)" }   # along (1, 0, -1)/sqrt(2)
  - { name: left_finger, parent: wrist, transform: "Ty(finger)" }
  - { name: right_finger, parent: wrist, transform: "Ty(finger_right)" }
