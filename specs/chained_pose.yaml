kingen: 1
name: chained_pose
description: Chained pose description BKS -> 1 -> 2 (Raumkinematik slides, Verkettete Lagebeschreibung)
joints: []
frames:
  - { name: H1, parent: world, transform: "T(3, 3, 0) Rz(deg(90))" }
  - { name: H2, parent: H1,    transform: "T(-5, -5, 0) Rz(deg(-180))" }
