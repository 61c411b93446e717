# an unknown key in a joint
# expect: unknown_key at 6:32: unknown key 'limit' in a joint (expected one of: name, type, limits, velocity, urdf_name)
kingen: 1
name: arm
joints:
  - { name: q, type: revolute, limit: [0, 1] }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
