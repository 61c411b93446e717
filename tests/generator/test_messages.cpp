// Diagnostics that quote an expression are the same in every run: GiNaC's own printer orders terms and factors by
// hashes that change between processes (address randomisation), so each case runs kingen in fresh processes.
#include "cli_runner.hpp"

#include <catch2/catch.hpp>

#include <set>
#include <string>
#include <vector>

using kingen::test::Run;
using kingen::test::run_kingen;
using kingen::test::TempDir;
using kingen::test::write_file;

namespace {

// Enough runs that differing hashes show: before the fix, `Tz(q2*q1)` read "(as q2*q1)" in 1 to 4 runs of 10.
constexpr int runs = 10;

struct Case {
    const char* name;
    const char* frames;  // the spec's 'frames' entries (joints q1, q2, q3 revolute, d1, d2 prismatic; parameter k: 1)
    std::vector<std::string> arguments;  // after the spec's path; `check` when empty
    const char* message;                 // the stable spelling the error must contain
};

std::string spec_text(const std::string& frames) {
    return "kingen: 1\nname: arm\nparameters:\n  k: 1\njoints:\n"
           "  - { name: q1, type: revolute }\n  - { name: q2, type: revolute }\n  - { name: q3, type: revolute }\n"
           "  - { name: d1, type: prismatic }\n  - { name: d2, type: prismatic }\n"
           "frames:\n" + frames;
}

}  // namespace

TEST_CASE("diagnostics quoting expressions print them the same in every run", "[messages][cli]") {
    const std::vector<Case> cases = {
        {"a product of joints", "  - { name: link, parent: world, transform: \"Rz(q1) Tz(q2*q1)\" }\n", {},
         "joint 'q1' enters non-affinely in frame 'link' (as q1*q2)"},
        {"a sum of a product and a power", "  - { name: link, parent: world, transform: \"Rz(q1*q2 + q3^2)\" }\n", {},
         "joint 'q1' enters non-affinely in frame 'link' (as q3^2 + q1*q2)"},
        {"a complex value with several terms",
         "  - { name: link, parent: world, transform: \"Rz(q1) Rz(q2) Rz(q3) Tx(d1 + d2*sqrt(k - 2))\" }\n", {},
         "'d1 + d2*sqrt(k - 2)' is d1 + I*d2 at the parameters' defaults, not a real number"},
        {"an expression that --param makes complex",
         "  - { name: link, parent: world, transform: \"Rz(q1) Rz(q2) Rz(q3) Tx(d1) Tz(d2) Tz(sqrt(k^3 + k^2 + k))\" }\n",
         {"eval", "--frame", "link", "--q", "0,0,0,0,0", "--param", "k=-1"},
         "the spec expression sqrt(k + k^2 + k^3) is not a finite real number"},
    };
    const TempDir dir;
    for (const Case& c : cases)
        DYNAMIC_SECTION(c.name) {
            const std::string spec = dir / "spec.yaml";
            write_file(spec, spec_text(c.frames));
            std::vector<std::string> command = {c.arguments.empty() ? "check" : c.arguments.front(), spec};
            if (!c.arguments.empty()) command.insert(command.end(), c.arguments.begin() + 1, c.arguments.end());
            std::multiset<std::string> errors;
            for (int i = 0; i < runs; ++i) {
                const Run run = run_kingen(command);
                CHECK(run.exit_code == 1);
                errors.insert(run.err);
            }
            const std::set<std::string> distinct(errors.begin(), errors.end());
            std::string counts;
            for (const std::string& err : distinct) counts += std::to_string(errors.count(err)) + " of " + std::to_string(runs) + " runs: " + err;
            INFO(counts);
            CHECK(distinct.size() == 1);
            for (const std::string& err : distinct) CHECK_THAT(err, Catch::Contains(c.message));
        }
}
