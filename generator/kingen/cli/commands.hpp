// The `kingen` subcommands: each adds itself to the app, with its options and a callback that runs it.
#pragma once

#include "kingen/cli/input.hpp"

#include <CLI/CLI.hpp>

#include <iosfwd>
#include <string>

namespace kingen::cli {

// Each adds its subcommand to `app`; when that subcommand is the one parsed, its callback runs it (writing to
// std::cout, failing by kingen::Error) and stores its exit code in `exit_code`, which must outlive app.parse().
void add_check(CLI::App& app, int& exit_code);
void add_print(CLI::App& app, int& exit_code);
void add_generate(CLI::App& app, int& exit_code);
void add_stats(CLI::App& app, int& exit_code);
void add_eval(CLI::App& app, int& exit_code);
void add_draw(CLI::App& app, int& exit_code);
void add_report(CLI::App& app, int& exit_code);

void add_import(CLI::App& app, int& exit_code);

// `kingen check SPEC`'s work: the summary on `out`, warnings through kingen's warning channel (stderr).
int check(const Input& input, std::ostream& out);

}  // namespace kingen::cli
