#include "kingen/emit/write_files.hpp"

#include "kingen/error.hpp"

#include <filesystem>
#include <fstream>

namespace kingen::emit {

void write_files(const std::vector<OutputFile>& files) {
    namespace fs = std::filesystem;
    std::vector<fs::path> temporaries;
    const auto discard = [&] {
        std::error_code ignored;
        for (const fs::path& t : temporaries) fs::remove(t, ignored);
    };
    try {
        for (const OutputFile& f : files) {
            const fs::path target(f.path);
            if (target.has_parent_path()) fs::create_directories(target.parent_path());
            fs::path temporary = target;
            temporary += ".kingen-tmp";
            temporaries.push_back(temporary);
            std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
            out << f.content;
            out.close();
            if (!out) throw Error({f.path, 0, 0}, "cannot write the output file");
        }
        for (std::size_t i = 0; i < files.size(); ++i) {
            std::error_code failed;
            fs::rename(temporaries[i], files[i].path, failed);
            if (failed) throw Error({files[i].path, 0, 0}, "cannot write the output file: " + failed.message());
        }
    } catch (const fs::filesystem_error& e) {
        discard();
        throw Error({e.path1().string(), 0, 0}, std::string("cannot write output: ") + e.code().message());
    } catch (...) {
        discard();
        throw;
    }
}

}  // namespace kingen::emit
