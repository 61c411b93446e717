# no 'kingen:'
# expect: missing_key at 3:1: the spec needs 'kingen'
name: arm
joints: []
