// Diagnostics: a source location in a spec file and the error that carries it to the user.
#pragma once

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

// Formats as "file:line:column: error: message", the form compilers and editors understand.
class Error : public std::runtime_error {
public:
    Error(const Location& where, const std::string& message);
    explicit Error(const std::string& message);  // no location: command-line misuse

    const Location& where() const { return where_; }
    const std::string& message() const { return message_; }

private:
    Location where_;
    std::string message_;
};

}  // namespace kingen
