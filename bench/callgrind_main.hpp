// The command line the callgrind drivers share with scripts/bench_callgrind.sh: `DRIVER KERNEL CALLS` runs one
// kernel CALLS times and prints how many configurations one call evaluates; KERNEL baseline runs the loop alone and
// prints nothing, `--list` prints the kernels; an unknown kernel exits 2.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace kingen::bench {

// run(kernel, calls) runs `kernel` (baseline and --list included) and returns the configurations per call, 0 where
// it has no such kernel.
template <class Run>
int callgrind_main(int argc, char** argv, Run run) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s KERNEL CALLS\n", argv[0]);
        return 2;
    }
    const std::string kernel = argv[1];
    const int configurations = run(kernel, std::atol(argv[2]));
    if (kernel == "baseline" || kernel == "--list") return 0;
    if (configurations == 0) {
        std::fprintf(stderr, "unknown kernel %s\n", kernel.c_str());
        return 2;
    }
    std::printf("%d\n", configurations);
    return 0;
}

}  // namespace kingen::bench
