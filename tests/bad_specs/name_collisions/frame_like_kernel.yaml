# a frame named like another frame's kernel
# expect: name_collision at 9:5: frame 'and_jacobian_tool' would make pose_and_jacobian_tool, which is also the name of the pose_and_jacobian kernel of frame 'tool'; rename the frame
# through: generate
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: and_jacobian_tool, parent: world, transform: "Rz(q) Ty(1)" }    # <-
  - { name: tool, parent: world, transform: "Rz(q) Tx(1)" }
