# a joint without a type
# expect: missing_key at 6:5: joint 'q' needs 'type'
kingen: 1
name: arm
joints:
  - { name: q }    # <-
