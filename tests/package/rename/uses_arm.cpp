// A consumer of the header named arm.hpp: prints the spec's l2 as generated into it.
#include <iostream>

#include "arm.hpp"
#include "base.hpp"

int main() { std::cout << arm::Params{}.l2 << ' ' << base::Params{}.l2 << '\n'; }
