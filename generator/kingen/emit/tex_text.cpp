// LaTeX escaping.
#include "kingen/emit/tex_text.hpp"

#include <array>
#include <utility>

namespace kingen::emit {

std::string tex_text(const std::string& text) {
    static const std::array<std::pair<const char*, const char*>, 7> symbols = {{{"Φ", "$\\Phi$"}, {"ω", "$\\omega$"},
        {"×", "$\\times$"}, {"·", "$\\cdot$"}, {"≥", "$\\geq$"}, {"∂", "$\\partial$"}, {"ö", "\\\"o"}}};
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
        bool replaced = false;
        for (const auto& [symbol, command] : symbols)
            if (text.compare(i, std::char_traits<char>::length(symbol), symbol) == 0) {
                out += command;
                i += std::char_traits<char>::length(symbol);
                replaced = true;
                break;
            }
        if (replaced) continue;
        const char c = text[i++];
        switch (c) {
            case '\\': out += "\\textbackslash{}"; break;
            case '{': case '}': case '$': case '&': case '#': case '%': case '_': out += '\\'; out += c; break;
            case '^': out += "\\^{}"; break;
            case '~': out += "\\~{}"; break;
            default: out += c;
        }
    }
    return out;
}

}  // namespace kingen::emit
