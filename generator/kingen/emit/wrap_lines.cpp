#include "kingen/emit/wrap_lines.hpp"

#include <sstream>
#include <vector>

namespace kingen::emit {
namespace {

struct Break {
    std::size_t at;    // the space that becomes the line break
    int depth;         // parentheses, brackets and braces open there
};

// Where `line` may break: the space after a comma, or the space before a binary operator of the printers.
std::vector<Break> breaks(const std::string& line) {
    std::vector<Break> out;
    int depth = 0;
    bool quoted = false;
    for (std::size_t i = 0; i + 2 < line.size(); ++i) {
        const char c = line[i];
        if (c == '"' && (i == 0 || line[i - 1] != '\\')) quoted = !quoted;
        if (quoted) continue;
        // Template brackets nest; a relational ` < ` and C's `->` do not.
        const bool angle = (c == '<' || c == '>') && i > 0 && line[i - 1] != ' ' && line[i - 1] != '-';
        if (c == '(' || c == '[' || c == '{' || (angle && c == '<')) ++depth;
        if (c == ')' || c == ']' || c == '}' || (angle && c == '>')) --depth;
        if (c == ',' && line[i + 1] == ' ') out.push_back({i + 1, depth});
        if (c == ' ' && line[i + 2] == ' ' && (line[i + 1] == '+' || line[i + 1] == '-' || line[i + 1] == '?' || line[i + 1] == ':'))
            out.push_back({i, depth});
    }
    return out;
}

// A comment breaks at its last space that fits and goes on as a comment.
std::string wrap_comment(std::string line, std::size_t indent, std::size_t width) {
    const std::string continuation = std::string(indent, ' ') + "// ";
    std::string out;
    while (line.size() > width) {
        const std::size_t at = line.rfind(' ', width);
        if (at == std::string::npos || at < continuation.size()) break;
        out += line.substr(0, at) + "\n";
        line = continuation + line.substr(at + 1);
    }
    return out + line;
}

std::string wrap_line(std::string line, std::size_t width) {
    const std::size_t indent = line.find_first_not_of(' ');
    if (indent == std::string::npos) return line;
    if (line.compare(indent, 2, "//") == 0) return wrap_comment(line, indent, width);
    const std::string continuation(indent + 4, ' ');
    std::string out;
    while (line.size() > width) {
        // Among the break points that fit, the outermost, and of those the last; else the first past the width.
        const Break* best = nullptr;
        std::vector<Break> candidates = breaks(line);
        for (const Break& b : candidates)
            if (b.at > continuation.size() && b.at <= width && (!best || b.depth <= best->depth)) best = &b;
        for (const Break& b : candidates)
            if (!best && b.at > width) best = &b;
        if (!best) break;
        out += line.substr(0, best->at) + "\n";
        line = continuation + line.substr(best->at + 1);
    }
    return out + line;
}

}  // namespace

std::string wrap_lines(const std::string& text, std::size_t width) {
    std::istringstream in(text);
    std::string out, line;
    while (std::getline(in, line)) out += wrap_line(line, width) + "\n";
    if (!text.empty() && text.back() != '\n') out.pop_back();
    return out;
}

}  // namespace kingen::emit
