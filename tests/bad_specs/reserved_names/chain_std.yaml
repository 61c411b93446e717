# the chain named std
# expect: reserved_namespace at 4:7: the chain name 'std' is a namespace the generated C++ header uses (std, Eigen, xsimd, detail); choose another name
kingen: 1
name: std    # <-
joints: []
