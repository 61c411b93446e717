# an unknown key in a frame
# expect: unknown_key at 8:34: unknown key 'transfrom' in a frame (expected one of: name, parent, transform, urdf_name)
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: world, transfrom: "Rz(q)" }    # <-
