kingen: 1
name: rpy_pose
description: Pose from the description vector (-7, 0, 8, 0 deg, 90 deg, 90 deg), roll-pitch-yaw (Raumkinematik slides)
joints: []
frames:
  - { name: object, parent: world, transform: "T(-7, 0, 8) RPY(0, deg(90), deg(90))" }
outputs:
  - { orientation: object, as: rpy }        # the slides' way back: (0, 90 deg, 90 deg) with the free angle 0
