// `kingen generate`: writes the kernels of a spec as C++ (<name>.hpp), C (<name>.h) or a Python module (<name>.hpp,
// <name>_py.cpp, <name>.pyi), or with --list-outputs names the files it would write, or with --check compares them
// with the files on disk.
#include "kingen/cli/commands.hpp"

#include "kingen/derive/kernels.hpp"
#include "kingen/emit/c_header.hpp"
#include "kingen/emit/cpp_header.hpp"
#include "kingen/emit/declared_names.hpp"
#include "kingen/emit/python_api.hpp"
#include "kingen/emit/python_module.hpp"
#include "kingen/emit/python_stub.hpp"
#include "kingen/emit/write_files.hpp"
#include "kingen/error.hpp"
#include "kingen/ik/lower.hpp"
#include "kingen/opt/passes.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace kingen::cli {
namespace {

struct GenerateOptions {
    Input input;
    std::string output_dir;
    std::string lang = "cpp";   // cpp | c | python
    bool simd = false;          // vector sin/cos and batch kernels (SLEEF, xsimd); C++ and Python only
    std::string name;           // header and namespace name instead of the spec's `name:`
    bool list_outputs = false;  // print the paths of the files it would write instead of writing them
    bool check = false;         // compare the files it would write with those on disk instead of writing them
};

// Why the file on disk is not `f` byte for byte, or nothing when it is.
std::string staleness(const emit::OutputFile& f) {
    std::ifstream in(f.path, std::ios::binary);
    if (!std::filesystem::is_regular_file(f.path) || !in) return "missing";
    std::ostringstream on_disk;
    on_disk << in.rdbuf();
    return on_disk.str() == f.content ? "" : "out of date: it differs from what generate would write";
}

// The files of the language, in the order written: the header, and for Python the module's source and stub.
std::vector<std::string> file_names(const model::Model& m, const std::string& lang) {
    if (lang == "c") return {emit::c_header_file(m)};
    if (lang == "python") return {emit::cpp_header_file(m), emit::python_module_file(m), emit::python_stub_file(m)};
    return {emit::cpp_header_file(m)};
}

int generate(const GenerateOptions& o, std::ostream& out) {
    model::Model m = load(o.input);
    if (!o.name.empty()) m.name = o.name;
    const bool c = o.lang == "c", python = o.lang == "python";
    if (c && o.simd) throw Error("--simd writes C++: it cannot be combined with --lang c");
    if (python) emit::check_python_names(m);
    std::vector<std::string> paths;
    for (const std::string& name : file_names(m, o.lang)) paths.push_back((std::filesystem::path(o.output_dir) / name).string());
    if (o.list_outputs) {
        for (const std::string& path : paths) out << path << "\n";
        return 0;
    }
    // Listing names files only: a name the header would declare twice is found here, after the kernels are
    // built (whether a kernel has a _batch function depends on its optimised program), and before writing.
    std::vector<ir::Kernel> kernels;
    for (ir::Kernel& k : derive::all_kernels(m)) kernels.push_back(opt::optimise(std::move(k)));
    const emit::HeaderLanguage language = c ? emit::HeaderLanguage::c : o.simd ? emit::HeaderLanguage::cpp_simd : emit::HeaderLanguage::cpp;
    emit::check_declared_names(m, kernels, language);
    std::vector<ik::IkKernel> iks;
    for (const model::IkOutput& output : m.iks) {
        iks.push_back(ik::ik_kernel(m, output));
        iks.back().kernel = opt::optimise(std::move(iks.back().kernel));
    }
    std::vector<emit::OutputFile> files = {
        {paths[0], c ? emit::c_header(m, kernels, iks) : emit::cpp_header(m, kernels, {o.simd}, iks)}};
    if (python) {
        files.push_back({paths[1], emit::python_module(m, kernels, o.simd, iks)});
        files.push_back({paths[2], emit::python_stub(m, kernels, o.simd, iks)});
    }
    if (o.check) {
        for (const emit::OutputFile& f : files)
            if (const std::string why = staleness(f); !why.empty())
                throw Error({f.path, 0, 0}, why + "; run generate without --check to write it");
        for (const emit::OutputFile& f : files) out << f.path << " is up to date\n";
        return 0;
    }
    emit::write_files(files);
    out << "wrote ";
    for (std::size_t i = 0; i < paths.size(); ++i) out << (i ? ", " : "") << paths[i];
    const std::size_t functions = kernels.size() + iks.size();
    out << " (" << functions << (functions == 1 ? " function)\n" : " functions)\n");
    return 0;
}

}  // namespace

void add_generate(CLI::App& app, int& exit_code) {
    const auto o = std::make_shared<GenerateOptions>();
    CLI::App* command =
        app.add_subcommand("generate", "write the kernels as C++ (<name>.hpp), C (<name>.h) or a Python module (<name>_py.cpp)");
    add_input(*command, o->input);
    CLI::Option* output =
        command->add_option("-o,--output", o->output_dir, "output directory (required unless --list-outputs)");
    command->add_option("--lang", o->lang,
                        "cpp (default): Eigen templates; c: a C99 header with flat arrays; python: the C++ header, a "
                        "pybind11 module over it for NumPy (<name>_py.cpp) and its stub (<name>.pyi)")
        ->check(CLI::IsMember({"cpp", "c", "python"}));
    command->add_flag("--simd", o->simd,
                      "sin/cos of all angles by one vector call (SLEEF) and <kernel>_batch functions (xsimd)");
    command->add_option("--name", o->name, "name the header and namespace NAME instead of the spec's name:")
        ->check(chain_name_problem);
    CLI::Option* list_outputs =
        command->add_flag("--list-outputs", o->list_outputs,
                          "print the paths of the files generate would write, one per line, and write nothing");
    command->add_flag("--check", o->check,
                      "write nothing; exit 1 naming a file generate would write that is missing or differs on disk")
        ->excludes(list_outputs);
    command->callback([o, output, &exit_code] {
        // Listing needs no directory: without one, the paths are relative to the output directory.
        if (!o->list_outputs && output->count() == 0) throw CLI::RequiredError(output->get_name());
        exit_code = generate(*o, std::cout);
    });
}

}  // namespace kingen::cli
