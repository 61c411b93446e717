// Errors: a source location in a spec file and the error that carries a diagnostic there to the user.
#pragma once

#include <fmt/format.h>

#include <optional>
#include <stdexcept>
#include <string>

namespace kingen {

// 1-based line and column; line 0 means "the file as a whole".
struct Location {
    std::string file;
    int line = 0;
    int column = 0;
    // The text it locates stands verbatim on the line from `column` on (not a multi-line or escaped
    // scalar), so that positions inside it are columns too.
    bool verbatim = true;

    Location shifted(int columns) const { return verbatim ? Location{file, line, column + columns, true} : *this; }
};

// Every diagnostic about a spec is listed, with its message, in kingen/diagnostics.hpp.
enum class Diagnostic : int;
enum class Severity { error, warning };

// "file:line:column: severity: message", the form compilers and editors understand.
std::string located(const Location& where, const char* severity, const std::string& message);

// The message of `d` with its arguments; `d` must have the severity it is reported with.
std::string diagnostic_message(Diagnostic d, Severity severity, fmt::format_args args);

class Error : public std::runtime_error {
public:
    // A spec diagnostic at `where`: Error(name.where, Diagnostic::undefined_symbol, name.value).
    template <typename... Args>
    Error(const Location& where, Diagnostic d, const Args&... args)
        : Error(diagnostic_message(d, Severity::error, fmt::make_format_args(args...)), where, d) {}
    Error(const Location& where, const std::string& message);  // not about the spec's text: an output file
    explicit Error(const std::string& message);               // no location: command-line misuse

    const Location& where() const { return where_; }
    const std::string& message() const { return message_; }
    // Which diagnostic of the list this is; none for output files and command-line misuse.
    std::optional<Diagnostic> diagnostic() const { return diagnostic_; }

private:
    Error(const std::string& message, const Location& where, std::optional<Diagnostic> d);

    Location where_;
    std::string message_;
    std::optional<Diagnostic> diagnostic_;
};

}  // namespace kingen
