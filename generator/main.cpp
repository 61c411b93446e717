// The kingen command line: each subcommand (check, print, generate, stats, eval, draw, report, import) adds itself; errors become exit code 1.
#include "kingen/cli/commands.hpp"
#include "kingen/emit/write_files.hpp"
#include "kingen/error.hpp"
#include "kingen/version.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
    using namespace kingen;
    emit::remove_temporaries_on_signals();  // an interrupted generate leaves no temporary behind
    CLI::App app{"kingen: symbolic kinematics of chains, and C++ generated from them"};
    app.set_version_flag("--version", std::string("kingen ") + version);
    app.require_subcommand(1);
    int exit_code = 1;  // set by the subcommand that runs
    cli::add_check(app, exit_code);
    cli::add_print(app, exit_code);
    cli::add_generate(app, exit_code);
    cli::add_stats(app, exit_code);
    cli::add_eval(app, exit_code);
    cli::add_draw(app, exit_code);
    cli::add_report(app, exit_code);
    cli::add_import(app, exit_code);

    try {
        app.parse(argc, argv);  // runs the parsed subcommand's callback
        return exit_code;
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
        std::cerr << "kingen: error: " << e.what() << "\n" << "run 'kingen --help' for usage\n";
    } catch (const Error& e) {
        std::cerr << "kingen: " << e.what() << "\n";
    } catch (const std::exception& e) {
        std::cerr << "kingen: error: " << e.what() << "\n";
    }
    return 1;
}
