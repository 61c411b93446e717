# a frame named like a table (C)
# expect: name_collision at 9:5: frame 'kernels' would make arm_pose_kernels, which is also the name of a table of the generated header
# through: generate_c
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: kernels, parent: world, transform: "Rz(q) Tx(1)" }    # <-
