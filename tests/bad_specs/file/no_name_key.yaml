# no 'name:'
# expect: missing_key at 3:1: the spec needs 'name'
kingen: 1
joints: []
