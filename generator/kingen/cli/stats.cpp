// `kingen stats`: the operation counts of every kernel that `generate` writes.
#include "kingen/cli/commands.hpp"

#include "kingen/opt/kernel_counts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <memory>

namespace kingen::cli {
namespace {

struct StatsOptions {
    Input input;
    bool unoptimised = false;          // the kernels as derived, before the opt passes
};

// One row per kernel that `generate` writes, in the header's order, counted as the header's comments count.
int stats(const StatsOptions& o, std::ostream& out) {
    const model::Model m = load(o.input);
    const std::vector<std::pair<std::string, opt::OpCount>> rows = opt::kernel_counts(m, o.unoptimised);
    std::size_t width = 6;
    for (const auto& row : rows) width = std::max(width, row.first.size());
    out << fmt::format("{}: {} kernels{}\n", m.name, rows.size(), o.unoptimised ? " (unoptimised)" : "");
    out << fmt::format("{:<{}} {:>5} {:>5} {:>4} {:>6} {:>4} {:>4} {:>4} {:>5} {:>6} {:>5}\n", "kernel", width, "add", "mul",
                       "div", "sincos", "sin", "cos", "sqrt", "atan2", "select", "temps");
    for (const auto& [name, n] : rows)
        out << fmt::format("{:<{}} {:>5} {:>5} {:>4} {:>6} {:>4} {:>4} {:>4} {:>5} {:>6} {:>5}\n", name, width, n.add, n.mul,
                           n.div, n.sincos, n.sin, n.cos, n.sqrt, n.atan2, n.select, n.temporaries);
    return 0;
}

}  // namespace

void add_stats(CLI::App& app, int& exit_code) {
    const auto o = std::make_shared<StatsOptions>();
    CLI::App* command = app.add_subcommand("stats", "count the operations of every generated kernel");
    add_input(*command, o->input);
    command->add_flag("--unoptimised", o->unoptimised, "count the kernels as derived, before the opt passes");
    command->callback([o, &exit_code] { exit_code = stats(*o, std::cout); });
}

}  // namespace kingen::cli
