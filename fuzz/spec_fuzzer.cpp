// libFuzzer target: the input as a kingen spec, read (spec::parse) and built into a model (model::build, which
// parses and checks every expression). A kingen::Error is the answer to bad input; anything else escaping, a
// crash, a hang or a sanitizer report is a finding.
#include "kingen/error.hpp"
#include "kingen/model/build.hpp"
#include "kingen/spec/load.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        kingen::model::build(kingen::spec::parse(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml"));
    } catch (const kingen::Error&) {
    }
    return 0;
}
