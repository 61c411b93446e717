# a point named like a C typedef: function
# expect: name_collision at 11:13: point 'function' would make arm_position_function, which is also the name of a type
# through: generate_c
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: function, frame: link, at: [0, 0, 1] }    # <-
