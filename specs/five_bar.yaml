kingen: 1
name: five_bar
description: Planar five-bar parallel robot, base joints at (-d, 0) and (d, 0), end effector where the distal links meet
parameters:
  d: 0.1                           # half the distance between the base joints
  l1: 0.25                         # proximal links
  l2: 0.3                          # distal links
joints:
  - { name: q1, type: revolute }   # left base joint (actuated)
  - { name: q2, type: revolute }   # right base joint (actuated)
  - { name: q3, type: revolute }   # left elbow
  - { name: q4, type: revolute }   # right elbow
frames:
  - { name: left_proximal,  parent: world,          transform: "Tx(-d) Rz(q1)" }
  - { name: left_distal,    parent: left_proximal,  transform: "Tx(l1) Rz(q3)" }
  - { name: right_proximal, parent: world,          transform: "Tx(d) Rz(q2)" }
  - { name: right_distal,   parent: right_proximal, transform: "Tx(l1) Rz(q4)" }
points:
  - { name: tip_left,  frame: left_distal,  at: [l2, 0, 0] }   # the end effector
  - { name: tip_right, frame: right_distal, at: [l2, 0, 0] }
loops:                             # the passive joint at the end effector
  - { name: closure, point: tip_left, to_point: tip_right, constrain: [x, y] }
independent: [q1, q2]
# Mobility 2; the distal links' tips reach each other while the elbows are at most 2 l2 apart.
