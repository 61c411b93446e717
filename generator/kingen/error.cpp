#include "kingen/error.hpp"

namespace kingen {

std::string located(const Location& where, const char* severity, const std::string& message) {
    std::string out = where.file;
    if (where.line > 0) {
        out += ':' + std::to_string(where.line);
        if (where.column > 0) out += ':' + std::to_string(where.column);
    }
    return out + ": " + severity + ": " + message;
}

Error::Error(const std::string& message, const Location& where, std::optional<Diagnostic> d)
    : std::runtime_error(located(where, "error", message)), where_(where), message_(message), diagnostic_(d) {}

Error::Error(const Location& where, const std::string& message) : Error(message, where, std::nullopt) {}

Error::Error(const std::string& message) : std::runtime_error("error: " + message), message_(message) {}

}  // namespace kingen
