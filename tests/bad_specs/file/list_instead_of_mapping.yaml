# a list instead of a mapping
# expect: not_a_mapping at 3:1: the spec must be a mapping
- kingen: 1
