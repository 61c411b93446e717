# two documents in one file
# expect: second_document at 6:1: a second YAML document; a spec file holds one
kingen: 1
name: arm
joints: []
---    # <-
kingen: 1
name: other
