// XML escaping and the replacement of what XML cannot hold.
#include "kingen/emit/xml_text.hpp"

namespace kingen::emit {
namespace {

// The length of the well-formed UTF-8 sequence at s[i] (overlong forms, surrogates and values beyond U+10FFFF
// refused), or 0.
std::size_t utf8_length(const std::string& s, std::size_t i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char c = byte(i);
    std::size_t n = 0;
    unsigned long value = 0, least = 0;
    if (c >= 0xC2 && c <= 0xDF) n = 2, value = c & 0x1Fu, least = 0x80;
    else if (c >= 0xE0 && c <= 0xEF) n = 3, value = c & 0x0Fu, least = 0x800;
    else if (c >= 0xF0 && c <= 0xF4) n = 4, value = c & 0x07u, least = 0x10000;
    else return 0;
    if (i + n > s.size()) return 0;
    for (std::size_t k = 1; k < n; ++k) {
        if ((byte(i + k) & 0xC0u) != 0x80u) return 0;
        value = value << 6 | (byte(i + k) & 0x3Fu);
    }
    if (value < least || value > 0x10FFFF || (value >= 0xD800 && value <= 0xDFFF) || value == 0xFFFE || value == 0xFFFF) return 0;
    return n;
}

}  // namespace

std::string xml_text(const std::string& text) {
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c >= 0x80) {
            const std::size_t n = utf8_length(text, i);
            out += n ? text.substr(i, n) : "?";
            i += n ? n : 1;
            continue;
        }
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#39;"; break;
            default: out += (c < 0x20 && c != '\t' && c != '\n') || c == 0x7F ? '?' : static_cast<char>(c);
        }
        ++i;
    }
    return out;
}

}  // namespace kingen::emit
