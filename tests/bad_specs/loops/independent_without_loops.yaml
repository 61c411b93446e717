# 'independent' without loops
# expect: independent_without_loops at 9:15: 'independent' needs 'loops': without them every joint is independent
kingen: 1
name: arm
joints:
  - { name: q, type: revolute }
frames:
  - { name: a, parent: world, transform: "Rz(q) Tx(1)" }
independent: [q]    # <-
