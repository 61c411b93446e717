# an unclosed flow sequence
# yaml-cpp notices it at the end of the text
# expect: invalid_yaml at 7:1: invalid YAML: end of sequence flow not found
kingen: 1
name: arm
joints: [ { name: q, type: revolute }
