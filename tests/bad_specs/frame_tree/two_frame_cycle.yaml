# a -> b -> a
# expect: parent_cycle at 7:24: frame 'a' is on a cycle of parents and never reaches 'world'
kingen: 1
name: arm
joints: []
frames:
  - { name: a, parent: b }    # <-
  - { name: b, parent: a }
