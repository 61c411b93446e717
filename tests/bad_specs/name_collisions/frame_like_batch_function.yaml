# a frame named like another frame's _batch function (with --simd)
# expect: name_collision at 10:5: frame 'x_batch' would make pose_x_batch, which is also the name of the _batch function of the pose kernel of frame 'x'; rename the frame
# through: generate_simd
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: x, parent: world, transform: "Rz(q) Ty(1)" }
  - { name: x_batch, parent: world, transform: "Rz(q) Tx(1)" }    # <-
