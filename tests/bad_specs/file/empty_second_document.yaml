# an empty second document
# expect: second_document at 6:1: a second YAML document
kingen: 1
name: arm
joints: []
---
