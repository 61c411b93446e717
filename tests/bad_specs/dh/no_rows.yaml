# no rows
# expect: missing_key at 7:3: 'dh' needs 'rows'
kingen: 1
name: arm
joints: []
dh:
  convention: standard    # <- the table's mapping starts here
