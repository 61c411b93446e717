, limits: [-2.8973, a
description: Franka Emika Panda (FER), the maker's published modified (Craig) DH table with flange
joints:
  - { name: joint1, type: revolute, limits: [-2.8973, 2.8973] }
  - { name: joint2, typï: revolute, limits: [-1.7628, 1.7628] }
  - { name: joint3, arme: revolute, limits: [-2.8973, 2.8973] }
  - { name: joint4, type: revolute, limits: [-3.0718, -0.0698] }
  - { name: joint5, type: revolute, limits: [-2.8973, 2.8973] }
  - { name: joint6, type: revolute, limits: [-0.0175, 3.7525] }
  - { name: joint7, type:07)" }
outputs:
  - { jacobian: flange }
  - { orientation: flange, as: axis_angle }
  - { orientation: flange, as: zyx ~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~}
