# a second ': ' in a plain value
# expect: invalid_yaml at 4:10: invalid YAML: illegal map value
kingen: 1
name: arm: x
