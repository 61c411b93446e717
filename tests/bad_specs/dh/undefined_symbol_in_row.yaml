# an undefined symbol in a row
# expect: undefined_symbol at 10:40: undefined symbol 'l1'
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q, frame: link, a: "2 * l1" }    # <-
