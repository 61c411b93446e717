#include "kingen/error.hpp"

namespace kingen {
namespace {

std::string format(const Location& where, const std::string& message) {
    std::string out = where.file;
    if (where.line > 0) {
        out += ':' + std::to_string(where.line);
        if (where.column > 0) out += ':' + std::to_string(where.column);
    }
    return out + ": error: " + message;
}

}  // namespace

Error::Error(const Location& where, const std::string& message)
    : std::runtime_error(format(where, message)), where_(where), message_(message) {}

Error::Error(const std::string& message) : std::runtime_error("error: " + message), message_(message) {}

}  // namespace kingen
