// The `kingen` subcommands: each takes its parsed options, writes to the given streams, returns the exit code.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace kingen::cli {

struct PrintOptions {
    std::string spec;
    std::vector<std::string> frames;  // empty: every frame
    std::string from = "world";
    std::string format = "text";      // text | latex
    bool abbreviate = false;
};

struct GenerateOptions {
    std::string spec;
    std::string output_dir;
};

struct EvalOptions {
    std::string spec;
    std::string frame, point;          // exactly one of them
    std::string q;                     // "v1,v2,..."
    std::vector<std::string> params;   // "name=value"
    bool json = false;
};

int check(const std::string& spec, std::ostream& out);
int print(const PrintOptions& options, std::ostream& out);
int generate(const GenerateOptions& options, std::ostream& out);
int eval(const EvalOptions& options, std::ostream& out);

}  // namespace kingen::cli
