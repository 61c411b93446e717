kingen: 1
name: delta
description: Delta robot, three legs of actuated upper arms and lower arms on universal and spherical joints, platform kept parallel to the base
parameters:
  R: 0.2                           # base radius: the actuated joints' distance from the base centre
  r: 0.05                          # platform radius: the attachment points' distance from its centre
  L: 0.3                           # upper arms
  l: 0.5                           # lower arms
joints:
  - { name: theta1, type: revolute }  # actuated base joints, about each leg's tangential axis
  - { name: theta2, type: revolute }
  - { name: theta3, type: revolute }
  - { name: beta1,  type: revolute }  # elbows: universal joints Ry(beta) Rz(gamma), so that no lower arm
  - { name: gamma1, type: revolute }  # can spin about itself (its two ends are ball joints in a real delta)
  - { name: beta2,  type: revolute }
  - { name: gamma2, type: revolute }
  - { name: beta3,  type: revolute }
  - { name: gamma3, type: revolute }
  - { name: s1,     type: revolute }  # leg 1's wrist, a spherical joint Ry Rx Rz: singular only when the
  - { name: s2,     type: revolute }  # platform's z axis lies along the lower arm's y axis, far from the
  - { name: s3,     type: revolute }  # workspace
frames:                            # leg i at base angle 0, 120, 240 degrees; its x axis points outwards
  - { name: upper1, parent: world,  transform: "Tx(R) Ry(theta1)" }
  - { name: lower1, parent: upper1, transform: "Tx(L) Ry(beta1) Rz(gamma1)" }
  - { name: upper2, parent: world,  transform: "Rz(2*pi/3) Tx(R) Ry(theta2)" }
  - { name: lower2, parent: upper2, transform: "Tx(L) Ry(beta2) Rz(gamma2)" }
  - { name: upper3, parent: world,  transform: "Rz(4*pi/3) Tx(R) Ry(theta3)" }
  - { name: lower3, parent: upper3, transform: "Tx(L) Ry(beta3) Rz(gamma3)" }
  - { name: wrist,    parent: lower1, transform: "Tx(l) Ry(s1) Rx(s2) Rz(s3)" }
  - { name: platform, parent: wrist,  transform: "Tx(-r)" }   # the centre, r inwards from attachment 1
points:
  - { name: wrist2,  frame: lower2,   at: [l, 0, 0] }         # the lower arms' far ends
  - { name: wrist3,  frame: lower3,   at: [l, 0, 0] }
  - { name: attach2, frame: platform, at: [-r/2, r*sqrt(3)/2, 0] }    # r (cos, sin)(120 degrees)
  - { name: attach3, frame: platform, at: [-r/2, -r*sqrt(3)/2, 0] }   # r (cos, sin)(240 degrees)
  - { name: tcp,     frame: platform, at: [0, 0, -0.02] }
loops:
  - { name: level, frame: platform, to: world, constrain: [rx, ry, rz] }   # parallel to the base
  - { name: leg2, point: wrist2, to_point: attach2, constrain: [x, y, z] }
  - { name: leg3, point: wrist3, to_point: attach3, constrain: [x, y, z] }
independent: [theta1, theta2, theta3]
outputs:
  - { jacobian: tcp }
  - { jacobian: platform }
# 12 joints, 9 closure rows: mobility 3, the platform's translation.
