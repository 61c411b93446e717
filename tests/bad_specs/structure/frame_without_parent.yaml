# a frame without a parent
# expect: missing_key at 7:5: frame 'link' needs 'parent'
kingen: 1
name: arm
joints: []
frames:
  - { name: link, transform: "Tz(1)" }    # <-
