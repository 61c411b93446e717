# a limit naming a joint
# expect: undefined_symbol at 6:44: undefined symbol 'q'
kingen: 1
name: arm
joints:
  - { name: q, type: revolute, limits: [0, q] }    # <-
frames:
  - { name: link, parent: world, transform: "Rz(q)" }
