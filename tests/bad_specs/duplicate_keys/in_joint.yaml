# a key repeated in a joint
# expect: duplicate_key at 6:32: duplicate key 'name' in a joint
kingen: 1
name: arm
joints:
  - { name: q, type: revolute, name: r }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
