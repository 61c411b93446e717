// A consumer of the header named arm2.hpp: prints the spec's l2 as generated into it.
#include <iostream>

#include "arm2.hpp"
#include "base.hpp"

int main() { std::cout << arm2::Params{}.l2 << ' ' << base::Params{}.l2 << '\n'; }
