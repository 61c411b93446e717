# a tool with a parent
# expect: tool_with_parent at 11:33: the DH tool's parent is the last row's frame; remove 'parent'
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
dh:
  convention: standard
  rows:
    - { joint: q, frame: link }
  tool: { name: flange, parent: link, transform: "Tz(0.1)" }    # <-
