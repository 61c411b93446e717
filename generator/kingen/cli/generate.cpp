#include "kingen/cli/commands.hpp"

#include "kingen/derive/kernels.hpp"
#include "kingen/emit/cpp_header.hpp"
#include "kingen/emit/write_files.hpp"
#include "kingen/model/build.hpp"
#include "kingen/opt/passes.hpp"

#include <filesystem>
#include <ostream>

namespace kingen::cli {

int generate(const GenerateOptions& o, std::ostream& out) {
    model::Model m = model::load(o.spec);
    if (!o.name.empty()) m.name = o.name;
    std::vector<ir::Kernel> kernels;
    for (ir::Kernel& k : derive::all_kernels(m)) kernels.push_back(opt::optimise(std::move(k)));
    const std::string path = (std::filesystem::path(o.output_dir) / (m.name + ".hpp")).string();
    emit::write_files({{path, emit::cpp_header(m, kernels, {o.simd})}});
    out << "wrote " << path << " (" << kernels.size() << (kernels.size() == 1 ? " function)\n" : " functions)\n");
    return 0;
}

}  // namespace kingen::cli
