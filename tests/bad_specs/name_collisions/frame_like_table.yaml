# a frame named like a table (C++)
# expect: name_collision at 9:5: frame 'kernels' would make pose_kernels, which is also the name of a table of the generated header; rename the frame
# through: generate
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: kernels, parent: world, transform: "Rz(q) Tx(1)" }    # <-
