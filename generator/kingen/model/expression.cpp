#include "kingen/model/expression.hpp"

#include <cctype>
#include <cstdlib>

namespace kingen::model {
namespace {

// deg(x) = x·pi/180, folded as soon as it is built so that deg(90) is exactly Pi/2.
GiNaC::ex deg_eval(const GiNaC::ex& x) { return x * GiNaC::Pi / 180; }

DECLARE_FUNCTION_1P(deg)
REGISTER_FUNCTION(deg, eval_func(deg_eval))

const char* const functions[] = {"sin", "cos", "sqrt", "deg"};

bool is_function(const std::string& name) {
    for (const char* f : functions)
        if (name == f) return true;
    return false;
}

// GiNaC's default table knows every registered function; keep only the ones the spec format allows.
const GiNaC::prototype_table& allowed_functions() {
    static const GiNaC::prototype_table table = [] {
        GiNaC::prototype_table t;
        for (const auto& [proto, reader] : GiNaC::get_default_reader())
            if (proto.second == 1 && is_function(proto.first)) t[proto] = reader;
        return t;
    }();
    return table;
}

// "0.425" -> "(425/1000)", "1e-3" -> "(1/1000)": decimals become exact rationals, so that arithmetic on
// them cancels exactly and the emitted double is the correctly rounded value of what the user wrote.
std::string exact_number(const std::string& token) {
    std::string digits;
    long exponent = 0;
    std::size_t i = 0;
    bool point = false;
    for (; i < token.size() && (std::isdigit(static_cast<unsigned char>(token[i])) || token[i] == '.'); ++i) {
        if (token[i] == '.') {
            if (point) return token;  // malformed: let GiNaC's parser report it
            point = true;
        } else {
            digits += token[i];
            if (point) --exponent;
        }
    }
    if (i < token.size()) {
        if (token[i] != 'e' && token[i] != 'E') return token;
        char* end = nullptr;
        exponent += std::strtol(token.c_str() + i + 1, &end, 10);
        if (end != token.c_str() + token.size() || i + 1 == token.size()) return token;
    }
    if (digits.empty()) return token;
    const std::string power = "1" + std::string(static_cast<std::size_t>(exponent < 0 ? -exponent : exponent), '0');
    return exponent < 0 ? "(" + digits + "/" + power + ")" : "(" + digits + power.substr(1) + ")";
}

bool identifier_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

}  // namespace

bool is_expression_builtin(const std::string& name) {
    // GiNaC's lexer reads these as literals whatever the symbol table says.
    return name == "pi" || name == "Pi" || name == "I" || name == "Euler" || name == "Catalan" ||
           is_function(name);
}

ExpressionParser::ExpressionParser(GiNaC::symtab symbols) : symbols_(std::move(symbols)) {
    symbols_["pi"] = GiNaC::Pi;
}

GiNaC::ex ExpressionParser::parse(const std::string& text, const Location& where) const {
    // Check every name first, so that the error points at it rather than at the whole expression.
    bool any = false;
    std::string exact;  // `text` with its decimals written as rationals
    for (std::size_t i = 0; i < text.size();) {
        const char c = text[i];
        if (std::isspace(static_cast<unsigned char>(c))) { exact += text[i++]; continue; }
        any = true;
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
            const std::size_t start = i;
            while (i < text.size() && (identifier_char(text[i]) || text[i] == '.' ||
                                       ((text[i] == '+' || text[i] == '-') && (text[i - 1] == 'e' || text[i - 1] == 'E'))))
                ++i;
            exact += exact_number(text.substr(start, i - start));
            continue;
        }
        if (!identifier_start(c)) { exact += text[i++]; continue; }
        const std::size_t start = i;
        while (i < text.size() && identifier_char(text[i])) ++i;
        const std::string name = text.substr(start, i - start);
        exact += name;
        std::size_t next = i;
        while (next < text.size() && std::isspace(static_cast<unsigned char>(text[next]))) ++next;
        const Location at = where.shifted(static_cast<int>(start));
        if (next < text.size() && text[next] == '(') {
            if (!is_function(name))
                throw Error(at, "unknown function '" + name + "' (allowed: sin, cos, sqrt, deg)");
        } else if (is_function(name)) {
            throw Error(at, "'" + name + "' is a function; write " + name + "(x)");
        } else if (symbols_.count(name) == 0) {
            throw Error(at, "undefined symbol '" + name + "'");
        }
    }
    if (!any) throw Error(where, "empty expression");
    try {
        GiNaC::parser reader(symbols_, true, allowed_functions());
        return reader(exact);
    } catch (const GiNaC::parse_error& e) {
        throw Error(where, "cannot parse expression '" + text + "': " + e.what());
    } catch (const std::exception& e) {
        throw Error(where, "cannot parse expression '" + text + "': " + e.what());
    }
}

}  // namespace kingen::model
