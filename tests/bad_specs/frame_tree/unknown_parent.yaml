# an unknown parent
# expect: unknown_parent at 8:27: unknown parent frame 'base' of frame 'link'
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: link, parent: base, transform: "Rz(q)" }    # <-
