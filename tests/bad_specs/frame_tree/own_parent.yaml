# a frame that is its own parent
# expect: parent_cycle at 8:24: frame 'a' is on a cycle of parents
kingen: 1
name: arm
joints: []
frames:
  - { name: base, parent: world }
  - { name: a, parent: a }    # <-
