# the chain named detail
# expect: reserved_namespace at 4:7: the chain name 'detail' is a namespace the generated C++ header uses
kingen: 1
name: detail    # <-
joints: []
