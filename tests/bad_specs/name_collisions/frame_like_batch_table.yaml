# a frame named like a _batch table (with --simd)
# expect: name_collision at 9:5: frame 'batch_kernels' would make pose_batch_kernels, which is also the name of a table
# through: generate_simd
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: batch_kernels, parent: world, transform: "Rz(q) Tx(1)" }    # <-
