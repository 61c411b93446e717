kingen: 1
name: four_bar
description: Drake's planar four-bar linkage (four_bar.sdf), three revolute joints about y closed in x and z
parameters:
  a: 4.0                           # link A (crank), from the world origin
  b: 4.0                           # link B (coupler), from A's far end
  c: 4.0                           # link C (rocker)
  g: 2.0                           # C's pivot sits at world x = -g
joints:
  - { name: q_WA, type: revolute } # world -> A (actuated)
  - { name: q_AB, type: revolute } # A -> B
  - { name: q_WC, type: revolute } # world -> C
frames:                            # the sdf's poses: X_WA = I, X_AB = (4, 0.1, 0), X_WC = (-2, 0.2, 0)
  - { name: A, parent: world, transform: "Ry(q_WA)" }
  - { name: B, parent: A,     transform: "T(a, 0.1, 0) Ry(q_AB)" }
  - { name: C, parent: world, transform: "T(-g, 0.2, 0) Ry(q_WC)" }
points:                            # the far ends, where the sdf's bushing joins B and C
  - { name: B_end, frame: B, at: [b, 0, 0] }
  - { name: C_end, frame: C, at: [c, 0, 0] }
loops:                             # the joint between B and C: y may differ (the sdf's 0.1 and 0.2 offsets)
  - { name: closure, point: B_end, to_point: C_end, constrain: [x, z] }
independent: [q_WA]
# Closed at q_WA = atan2(sqrt(15), 1) with q_AB = q_WC = pi - q_WA (docs/conventions.md, "Four-bar linkage"); mobility 1.
