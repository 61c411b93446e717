#include "kingen/model/expression.hpp"

#include <cctype>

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
    for (std::size_t i = 0; i < text.size();) {
        const char c = text[i];
        if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }
        any = true;
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
            while (i < text.size() && (identifier_char(text[i]) || text[i] == '.' ||
                                       ((text[i] == '+' || text[i] == '-') && (text[i - 1] == 'e' || text[i - 1] == 'E'))))
                ++i;
            continue;
        }
        if (!identifier_start(c)) { ++i; continue; }
        const std::size_t start = i;
        while (i < text.size() && identifier_char(text[i])) ++i;
        const std::string name = text.substr(start, i - start);
        std::size_t next = i;
        while (next < text.size() && std::isspace(static_cast<unsigned char>(text[next]))) ++next;
        const Location at = where.shifted(static_cast<int>(start));
        if (next < text.size() && text[next] == '(') {
            if (!is_function(name))
                throw Error(at, "unknown function '" + name + "' (allowed: sin, cos, sqrt, deg)");
        } else if (symbols_.count(name) == 0) {
            throw Error(at, "undefined symbol '" + name + "'");
        }
    }
    if (!any) throw Error(where, "empty expression");
    try {
        GiNaC::parser reader(symbols_, true, allowed_functions());
        return reader(text);
    } catch (const GiNaC::parse_error& e) {
        throw Error(where.shifted(e.column > 0 ? static_cast<int>(e.column) - 1 : 0),
                    "cannot parse expression '" + text + "': " + e.what());
    } catch (const std::exception& e) {
        throw Error(where, "cannot parse expression '" + text + "': " + e.what());
    }
}

}  // namespace kingen::model
