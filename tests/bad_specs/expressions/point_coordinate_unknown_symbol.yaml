# a point coordinate naming an unknown symbol
# expect: undefined_symbol at 9:47: undefined symbol 'len'
kingen: 1
name: arm
joints: []
frames:
  - { name: link, parent: world }
points:
  - { name: tip, frame: link, at: [0, 0, "2 * len"] }    # <-
