# in a YAML block scalar, on its own line
# a block scalar's text starts on the line after its indicator
# expect: undefined_symbol at 13:10: undefined symbol 'len2'
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - name: link
    parent: world
    transform: >-
      Rz(q)
      Tz(len2)
