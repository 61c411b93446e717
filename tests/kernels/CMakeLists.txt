# kernel tests: generated code against the runtime and KDL
