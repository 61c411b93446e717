# a point named like a C typedef: entry
# expect: name_collision at 11:13: point 'entry' would make arm_position_entry, which is also the name of a type of the generated header; rename the point
# through: generate_c
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: entry, frame: link, at: [0, 0, 1] }    # <-
