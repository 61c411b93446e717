#include "kingen/model/expression.hpp"

#include "kingen/diagnostics.hpp"
#include "kingen/symbolic/print_text.hpp"

#include <cctype>
#include <cmath>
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

std::string function_list() {
    std::string list;
    for (const char* f : functions) list += std::string(list.empty() ? "" : ", ") + f;
    return list;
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

// The numbers an expression affine in its symbols stands for: its coefficients and its constant term.
// None when it is not affine.
std::vector<GiNaC::ex> affine_numbers(const GiNaC::ex& e) {
    GiNaC::exset symbols;
    for (auto i = e.preorder_begin(); i != e.preorder_end(); ++i)
        if (GiNaC::is_a<GiNaC::symbol>(*i)) symbols.insert(*i);
    std::vector<GiNaC::ex> numbers;
    GiNaC::exmap at_zero;
    for (const GiNaC::ex& s : symbols) {
        const GiNaC::ex k = e.diff(GiNaC::ex_to<GiNaC::symbol>(s));
        for (const GiNaC::ex& t : symbols)
            if (k.has(t)) return {};
        numbers.push_back(k);
        at_zero[s] = 0;
    }
    numbers.push_back(e.subs(at_zero));
    return numbers;
}

}  // namespace

bool is_expression_builtin(const std::string& name) {
    // GiNaC's lexer reads these as literals whatever the symbol table says.
    return name == "pi" || name == "Pi" || name == "I" || name == "Euler" || name == "Catalan" ||
           is_function(name);
}

ExpressionParser::ExpressionParser(GiNaC::symtab symbols, GiNaC::exmap defaults)
    : symbols_(std::move(symbols)), defaults_(std::move(defaults)) {
    symbols_["pi"] = GiNaC::Pi;
    reader_ = std::make_shared<GiNaC::parser>(symbols_, true, allowed_functions());
}

// What is left free at the defaults are joints.
void ExpressionParser::check_value(const GiNaC::ex& e, const std::string& text, const Location& where) const {
    GiNaC::ex value;
    try {
        value = at_defaults(e).evalf();
    } catch (const GiNaC::pole_error&) {
        throw Error(where, Diagnostic::divides_by_zero, text);
    }
    for (const GiNaC::ex& n : affine_numbers(value)) {
        if (!GiNaC::is_a<GiNaC::numeric>(n) || !n.info(GiNaC::info_flags::real))
            throw Error(where, Diagnostic::not_real, text, symbolic::to_text(value));
        if (!std::isfinite(GiNaC::ex_to<GiNaC::numeric>(n).to_double()))
            throw Error(where, Diagnostic::too_large, text, symbolic::to_text(value));
    }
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
            if (!is_function(name)) throw Error(at, Diagnostic::unknown_function, name, function_list());
        } else if (is_function(name)) {
            throw Error(at, Diagnostic::function_as_value, name);
        } else if (symbols_.count(name) == 0) {
            throw Error(at, Diagnostic::undefined_symbol, name);
        }
    }
    if (!any) throw Error(where, Diagnostic::empty_expression);
    // The diagnostics below are about the whole expression: point at its first character.
    static const char* const blanks = " \t\n\r\f\v";
    const std::size_t first = text.find_first_not_of(blanks);
    const std::string trimmed = text.substr(first, text.find_last_not_of(blanks) + 1 - first);
    const Location start = where.shifted(static_cast<int>(first));
    GiNaC::ex e;
    try {
        e = (*reader_)(exact);
    } catch (const GiNaC::pole_error&) {  // a literal 1/0
        throw Error(start, Diagnostic::divides_by_zero, trimmed);
    } catch (const std::exception& error) {
        throw Error(start, Diagnostic::cannot_parse, trimmed, error.what());
    }
    check_value(e, trimmed, start);
    return e;
}

}  // namespace kingen::model
