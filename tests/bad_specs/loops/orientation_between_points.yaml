# an orientation component of a loop from a point
# expect: orientation_component_needs_frames at 12:51: orientation components need a frame on both ends (frame: and to:)
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: a, parent: world, transform: "Rz(q) Tx(1)" }
points:
  - { name: tip, frame: a, at: [1, 0, 0] }
loops:
  - { name: c, point: tip, to: world, constrain: [rz] }    # <-
