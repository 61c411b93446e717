# a list as the name
# expect: not_a_value at 4:7: 'name' of the spec must be a single value
kingen: 1
name: [arm, leg]    # <-
joints: []
