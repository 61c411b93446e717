# a key repeated at the top level
# expect: duplicate_key at 5:1: duplicate key 'name' in the spec
kingen: 1
name: arm
name: arm2    # <-
joints: []
