# an unknown key at the top level
# expect: unknown_key at 5:1: unknown key 'joint' in the spec (expected one of: kingen, name, description
kingen: 1
name: arm
joint: []    # <-
