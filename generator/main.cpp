// The kingen command line: check, print, generate, stats and eval a chain spec.
#include "kingen/cli/commands.hpp"
#include "kingen/error.hpp"
#include "kingen/model/names.hpp"
#include "kingen/version.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
    using namespace kingen;
    CLI::App app{"kingen: symbolic kinematics of chains, and C++ generated from them"};
    app.set_version_flag("--version", std::string("kingen ") + version);
    app.require_subcommand(1);

    std::string check_spec;
    CLI::App* check = app.add_subcommand("check", "validate a spec and summarise it");
    check->add_option("spec", check_spec, "the spec file (YAML)")->required();

    cli::PrintOptions print;
    CLI::App* print_cmd = app.add_subcommand("print", "print symbolic homogeneous transforms H_world^F");
    print_cmd->add_option("spec", print.spec, "the spec file (YAML)")->required();
    print_cmd->add_option("--frame", print.frames, "frame(s) to print (default: all, and all points)");
    print_cmd->add_option("--from", print.from, "reference frame G: print H_G^F (default: world)");
    print_cmd->add_option("--format", print.format, "text or latex")->check(CLI::IsMember({"text", "latex"}));
    print_cmd->add_flag("--abbrev", print.abbreviate, "write c_phi1, s_phi12, ... with a legend");
    print_cmd->add_option("--jacobian", print.jacobian, "print the geometric Jacobian of frame or point F instead");
    print_cmd->add_option("--in", print.in, "with --jacobian: 'world' (default) or F itself (body coordinates)");
    print_cmd->add_option("--det", print.determinant, "print the determinant deciding singularity of F's Jacobian");
    print_cmd->add_flag("--loops", print.loops, "print the closure constraints Phi of the loops and Phi_q");
    print_cmd->add_option("--rotation", print.rotation, "print frame F's rotation in a parametrisation and its inverse");
    print_cmd->add_option("--as", print.as, "with --rotation: an Euler sequence (zyz, xyz, ...), rpy, quaternion, axis_angle");

    cli::GenerateOptions generate;
    CLI::App* generate_cmd = app.add_subcommand("generate", "write the C++ kernels <name>.hpp");
    generate_cmd->add_option("spec", generate.spec, "the spec file (YAML)")->required();
    generate_cmd->add_option("-o,--output", generate.output_dir, "output directory")->required();
    generate_cmd->add_flag("--simd", generate.simd,
                           "sin/cos of all angles by one vector call (SLEEF) and <kernel>_batch functions (xsimd)");
    generate_cmd->add_option("--name", generate.name, "name the header and namespace NAME instead of the spec's name:")
        ->check([](const std::string& s) {
            return model::is_valid_name(s) ? std::string() : "'" + s + "' is not a valid C++ identifier";
        });

    cli::StatsOptions stats;
    CLI::App* stats_cmd = app.add_subcommand("stats", "count the operations of every generated kernel");
    stats_cmd->add_option("spec", stats.spec, "the spec file (YAML)")->required();
    stats_cmd->add_flag("--unoptimised", stats.unoptimised, "count the kernels as derived, before the opt passes");

    cli::EvalOptions eval;
    CLI::App* eval_cmd = app.add_subcommand("eval", "evaluate numerically with the runtime (not generated code)");
    eval_cmd->add_option("spec", eval.spec, "the spec file (YAML)")->required();
    eval_cmd->add_option("--frame", eval.frame, "frame F: print H_world^F");
    eval_cmd->add_option("--point", eval.point, "point P: print its world position");
    eval_cmd->add_option("--q", eval.q, "joint values v1,v2,... in spec order");
    eval_cmd->add_option("--param", eval.params, "override a parameter: name=value (repeatable)");
    eval_cmd->add_flag("--jacobian", eval.jacobian, "print the geometric Jacobian (world coordinates) instead");
    eval_cmd->add_flag("--json", eval.json, "print JSON");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
        std::cerr << "kingen: error: " << e.what() << "\n" << "run 'kingen --help' for usage\n";
        return 1;
    }
    try {
        if (check->parsed()) return cli::check(check_spec, std::cout);
        if (print_cmd->parsed()) return cli::print(print, std::cout);
        if (generate_cmd->parsed()) return cli::generate(generate, std::cout);
        if (stats_cmd->parsed()) return cli::stats(stats, std::cout);
        return cli::eval(eval, std::cout);
    } catch (const Error& e) {
        std::cerr << "kingen: " << e.what() << "\n";
    } catch (const std::exception& e) {
        std::cerr << "kingen: error: " << e.what() << "\n";
    }
    return 1;
}
