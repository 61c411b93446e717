// libFuzzer target: the input as a robot description, read into a spec (urdf::parse) and built into a model. A
// kingen::Error is the answer to bad input; anything else escaping, a crash, a hang or a sanitizer report is a
// finding.
#include "kingen/error.hpp"
#include "kingen/model/build.hpp"
#include "kingen/urdf/read.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        kingen::model::build(kingen::urdf::parse(std::string(reinterpret_cast<const char*>(data), size), "fuzz.urdf"));
    } catch (const kingen::Error&) {
    }
    return 0;
}
