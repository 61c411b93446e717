# the chain named main (a namespace main is ill-formed)
# expect: c_reserved_name at 4:7: the chain name 'main' is reserved in C or C++ (a C keyword, main, or a name of the C library such as NAN or EOF)
kingen: 1
name: main    # <-
joints: []
