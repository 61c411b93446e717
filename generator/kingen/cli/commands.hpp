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
    std::string jacobian;             // print the Jacobian of this frame or point instead of poses
    std::string in = "world";         // ... expressed in world or in the target's own frame
    std::string determinant;          // print the singularity determinant of this frame's or point's Jacobian
    std::string rotation;             // print this frame's rotation as a product of elementary rotations, and back
    std::string as = "zyz";           // ... in this parametrisation
    bool loops = false;               // print the closure constraints Φ and Φ_q
};

struct GenerateOptions {
    std::string spec;
    std::string output_dir;
    bool simd = false;  // vector sin/cos and batch kernels (SLEEF, xsimd)
    std::string name;   // header and namespace name instead of the spec's `name:`
};

struct StatsOptions {
    std::string spec;
    bool unoptimised = false;          // the kernels as derived, before the opt passes
};

struct EvalOptions {
    std::string spec;
    std::string frame, point;          // exactly one of them
    bool jacobian = false;             // the Jacobian of the frame or point instead of its pose
    std::string q;                     // "v1,v2,..."
    std::vector<std::string> params;   // "name=value"
    bool json = false;
};

int check(const std::string& spec, std::ostream& out);
int print(const PrintOptions& options, std::ostream& out);
int generate(const GenerateOptions& options, std::ostream& out);
int eval(const EvalOptions& options, std::ostream& out);
int stats(const StatsOptions& options, std::ostream& out);

}  // namespace kingen::cli
