// What a file of tests/bad_specs/ must raise, read from the comment it opens with (tests/bad_specs/README.md).
#pragma once

#include "kingen/diagnostics.hpp"

#include <optional>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace kingen::test {

// How a case reads its spec: model::load, or `kingen generate` (C++, C++ --simd or --lang c) for the errors
// found only in the header it would write, or urdf::load then model::build for a robot description.
enum class Through { load, generate, generate_simd, generate_c, urdf };

// Loading the spec raises `id` (an error, or a warning of `kingen check`) at exactly line:column (0:0: at the file
// as a whole), with a message containing `message`.
struct Expectation {
    Diagnostic id;
    int line = 0, column = 0;
    std::string message;
    Through through = Through::load;
};

inline std::optional<Diagnostic> diagnostic_named(const std::string& name) {
    for (const DiagnosticInfo& d : all_diagnostics())
        if (name == d.name) return d.id;
    return std::nullopt;
}

// The lines of the comment a file opens with, without their comment markers: `# ` lines for a spec,
// `<!-- ... -->` lines for a robot description.
inline std::vector<std::string> leading_comment(const std::string& text, bool urdf) {
    static const std::regex yaml_comment(R"(#\s?(.*?)\s*)"), xml_comment(R"(<!--\s*(.*?)\s*-->\s*)");
    std::vector<std::string> lines;
    std::istringstream in(text);
    std::smatch m;
    for (std::string line; std::getline(in, line) && std::regex_match(line, m, urdf ? xml_comment : yaml_comment);)
        lines.push_back(m[1]);
    return lines;
}

// The expectation of a file of tests/bad_specs/ (`urdf`: a robot description); throws std::invalid_argument
// saying what is wrong when there is none or it is ill-formed.
inline Expectation read_expectation(const std::string& text, bool urdf) {
    static const std::regex expect(R"(expect:\s*(\w+) at (?:(\d+):(\d+)|(the file)): (\S.*))");
    static const std::regex through(R"(through:\s*(generate|generate_simd|generate_c))");
    Expectation e{};
    e.through = urdf ? Through::urdf : Through::load;
    bool expect_seen = false, through_seen = false;
    for (const std::string& line : leading_comment(text, urdf)) {
        std::smatch m;
        if (line.rfind("expect:", 0) == 0) {
            if (expect_seen) throw std::invalid_argument("a second 'expect:' line");
            if (!std::regex_match(line, m, expect))
                throw std::invalid_argument("'" + line + "' is not 'expect: <diagnostic> at <line>:<column>: <message>'"
                                            " (or 'at the file: <message>')");
            const std::optional<Diagnostic> id = diagnostic_named(m[1]);
            if (!id) throw std::invalid_argument("'" + m[1].str() + "' is no diagnostic of kingen/diagnostics.hpp");
            e.id = *id;
            if (!m[4].matched) {
                e.line = std::stoi(m[2]);
                e.column = std::stoi(m[3]);
                if (e.line < 1 || e.column < 1) throw std::invalid_argument("lines and columns count from 1");
            }
            e.message = m[5];
            expect_seen = true;
        } else if (line.rfind("through:", 0) == 0) {
            if (urdf) throw std::invalid_argument("a robot description is read through urdf::load, never 'through:'");
            if (through_seen) throw std::invalid_argument("a second 'through:' line");
            if (!std::regex_match(line, m, through))
                throw std::invalid_argument("'" + line + "' is not 'through: generate|generate_simd|generate_c'");
            e.through = m[1] == "generate" ? Through::generate
                        : m[1] == "generate_simd" ? Through::generate_simd : Through::generate_c;
            through_seen = true;
        }
    }
    if (!expect_seen) throw std::invalid_argument("no 'expect:' line in the comment the file opens with");
    return e;
}

}  // namespace kingen::test
