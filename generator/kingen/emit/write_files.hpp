// Writes generated files all-or-nothing: each goes to a temporary beside its target and is renamed into place
// only once every one of them was written, so a failing run leaves no half-written output.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace kingen::emit {

struct OutputFile {
    std::string path;
    std::string content;
};

// Creates missing directories. Throws kingen::Error when anything cannot be written.
void write_files(const std::vector<OutputFile>& files);

}  // namespace kingen::emit
