# the chain named stdout
# expect: c_reserved_name at 4:7: the chain name 'stdout' is reserved in C or C++
kingen: 1
name: stdout    # <-
joints: []
