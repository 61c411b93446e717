#include "kingen/model/expression.hpp"

#include "kingen/diagnostics.hpp"
#include "kingen/symbolic/is_a.hpp"
#include "kingen/symbolic/print_text.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <vector>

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

// Bounds on what an expression may ask GiNaC to build: its nesting (GiNaC's parser and evaluator recurse once
// per level), the digits and decimal exponent of a number, and the size of an exact power.
constexpr int max_depth = 200;
constexpr std::size_t max_digits = 1000;
constexpr long max_exponent = 1000;
constexpr double max_power_bits = 100000;

// Reads a decimal "0.425", "1e-3" as the exact rational it stands for, so that arithmetic on decimals cancels
// exactly and the emitted double is the correctly rounded value of what the user wrote. None when malformed;
// throws when it is beyond the bounds above.
std::optional<GiNaC::numeric> exact_number(const std::string& token, const Location& where) {
    std::string digits;
    long exponent = 0;
    std::size_t i = 0;
    bool point = false;
    const auto too_long = [&] {
        const std::string shown = token.size() > 40 ? token.substr(0, 40) + "..." : token;
        return Error(where, Diagnostic::number_too_long, shown, max_digits, max_exponent);
    };
    for (; i < token.size() && (std::isdigit(static_cast<unsigned char>(token[i])) || token[i] == '.'); ++i) {
        if (token[i] == '.') {
            if (point) return std::nullopt;
            point = true;
        } else {
            if (digits.empty() && token[i] == '0') { if (point) --exponent; continue; }  // leading zeros
            digits += token[i];
            if (point) --exponent;
        }
    }
    if (digits.size() > max_digits) throw too_long();
    if (i < token.size()) {
        if (token[i] != 'e' && token[i] != 'E') return std::nullopt;
        std::size_t k = i + 1;
        const bool negative = k < token.size() && token[k] == '-';
        if (k < token.size() && (token[k] == '-' || token[k] == '+')) ++k;
        if (k == token.size()) return std::nullopt;
        long written = 0;  // saturates: only its being beyond the bound matters
        for (; k < token.size(); ++k) {
            if (!std::isdigit(static_cast<unsigned char>(token[k]))) return std::nullopt;
            written = std::min(written * 10 + (token[k] - '0'), 10 * max_exponent);
        }
        exponent += negative ? -written : written;
    }
    if (digits.empty()) return i == 0 || (i == 1 && point) ? std::nullopt : std::optional<GiNaC::numeric>(0);
    if (std::labs(exponent) > max_exponent) throw too_long();
    const GiNaC::numeric scale = GiNaC::numeric(10).power(GiNaC::numeric(std::labs(exponent)));
    const GiNaC::numeric value(digits.c_str());
    return exponent < 0 ? value / scale : value * scale;
}

// The numbers of an expression are symbols while GiNaC parses it (so that it computes nothing); this puts
// them back bottom-up, refusing an exact power too large to compute before GiNaC computes it.
class PutNumbers : public GiNaC::map_function {
public:
    PutNumbers(const GiNaC::exmap& numbers, const std::string& text, const Location& where)
        : numbers_(numbers), text_(text), where_(where) {}

    GiNaC::ex operator()(const GiNaC::ex& e) override {
        if (GiNaC::is_a<GiNaC::symbol>(e)) {
            const auto n = numbers_.find(e);
            return n == numbers_.end() ? e : n->second;
        }
        if (!symbolic::is_a<GiNaC::power>(e)) return e.map(*this);
        const GiNaC::ex base = (*this)(e.op(0)), exponent = (*this)(e.op(1));
        if (symbolic::is_a<GiNaC::numeric>(exponent) && bits(base) * std::ceil(std::abs(GiNaC::ex_to<GiNaC::numeric>(exponent).to_double())) > max_power_bits)
            throw Error(where_, Diagnostic::power_too_large, text_, max_power_bits);
        // GiNaC throws these from inside the power's construction and leaks it: refuse them first.
        if (base.is_zero() && symbolic::is_a<GiNaC::numeric>(exponent) && !GiNaC::ex_to<GiNaC::numeric>(exponent).is_positive())
            throw exponent.is_zero() ? Error(where_, Diagnostic::zero_to_the_zero, text_)
                                     : Error(where_, Diagnostic::divides_by_zero_literally, text_);
        return GiNaC::pow(base, exponent);
    }

private:
    // The size in bits of the largest exact number in `e`.
    static double bits(const GiNaC::ex& e) {
        double most = 0;
        for (auto i = e.preorder_begin(); i != e.preorder_end(); ++i)
            if (symbolic::is_a<GiNaC::numeric>(*i) && i->info(GiNaC::info_flags::rational)) {
                const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(*i);
                most = std::max({most, n.numer().int_length() - 1.0, n.denom().int_length() - 1.0});
            }
        return most;
    }

    const GiNaC::exmap& numbers_;
    const std::string& text_;
    const Location& where_;
};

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

// Whether the call whose '(' is at `open` has exactly one argument: GiNaC's parser crashes on sin() and reports
// sin(1, 2) with its internals.
bool one_argument(const std::string& text, std::size_t open) {
    int depth = 0;
    bool any = false;
    for (std::size_t i = open + 1; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '(') ++depth;
        else if (c == ')' && depth-- == 0) return any;
        else if (c == ',' && depth == 0) return false;
        if (!std::isspace(static_cast<unsigned char>(c))) any = true;
    }
    return true;  // no closing parenthesis: GiNaC's parser reports that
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
    } catch (const std::domain_error&) {  // GiNaC's only one: 0^0
        throw Error(where, Diagnostic::zero_to_the_zero, text);
    }
    // A joint whose coefficient is zero there drives nothing.
    for (auto i = e.preorder_begin(); i != e.preorder_end(); ++i)
        if (GiNaC::is_a<GiNaC::symbol>(*i) && defaults_.count(*i) == 0 && !value.has(*i))
            throw Error(where, Diagnostic::vanishing_joint, GiNaC::ex_to<GiNaC::symbol>(*i).get_name(), text);
    for (const GiNaC::ex& n : affine_numbers(value)) {
        if (!symbolic::is_a<GiNaC::numeric>(n) || !n.info(GiNaC::info_flags::real))
            throw Error(where, Diagnostic::not_real, text, symbolic::to_text(value));
        if (!std::isfinite(GiNaC::ex_to<GiNaC::numeric>(n).to_double()))
            throw Error(where, Diagnostic::too_large, text, symbolic::to_text(value));
    }
}

GiNaC::ex ExpressionParser::parse(const std::string& text, const Location& where) const {
    // Check every name and number first, so that the error points at it rather than at the whole expression.
    bool any = false;
    std::string named;  // `text` with its numbers as the symbols of `numbers`
    // The parser's own table, built once (a copy per expression is quadratic); the numbers' placeholders n__<k> are
    // overwritten by each parse, and no spec name can mention one.
    GiNaC::symtab& symbols = reader_->get_syms();
    GiNaC::exmap numbers;
    // How deep GiNaC's parser will recurse: one level per open parenthesis and per sign before an operand.
    std::vector<int> open;  // the depth inside each open parenthesis
    int depth = 0;
    bool operand_expected = true;
    const auto deeper = [&](std::size_t i) {
        if (++depth > max_depth) throw Error(where.shifted(static_cast<int>(i)), Diagnostic::too_deep, max_depth);
    };
    for (std::size_t i = 0; i < text.size();) {
        const char c = text[i];
        if (std::isspace(static_cast<unsigned char>(c))) { named += text[i++]; continue; }
        any = true;
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
            const std::size_t start = i;
            while (i < text.size() && (identifier_char(text[i]) || text[i] == '.' ||
                                       ((text[i] == '+' || text[i] == '-') && (text[i - 1] == 'e' || text[i - 1] == 'E'))))
                ++i;
            const std::string token = text.substr(start, i - start);
            // GiNaC would read a malformed number by its own rules, without the bounds (1e-99999999999999.9).
            const std::optional<GiNaC::numeric> value = exact_number(token, where.shifted(static_cast<int>(start)));
            if (!value) throw Error(where.shifted(static_cast<int>(start)), Diagnostic::malformed_number, token);
            const std::string name = "n__" + std::to_string(numbers.size());  // "__": no spec name has it
            const GiNaC::symbol number(name);
            symbols[name] = number;
            numbers[number] = *value;
            named += name;
            operand_expected = false;
            continue;
        }
        if (!identifier_start(c)) {
            if (c == '(') {
                deeper(i);
                open.push_back(depth);
                operand_expected = true;
            } else if (c == ')') {
                if (!open.empty()) open.pop_back();
                depth = open.empty() ? 0 : open.back();  // the operand, and the signs before it, are done
                operand_expected = false;
            } else if ((c == '-' || c == '+') && operand_expected) {
                deeper(i);
            } else {
                depth = open.empty() ? 0 : open.back();  // the operand's signs are done
                operand_expected = true;
            }
            named += text[i++];
            continue;
        }
        const std::size_t start = i;
        while (i < text.size() && identifier_char(text[i])) ++i;
        const std::string name = text.substr(start, i - start);
        named += name;
        operand_expected = false;
        std::size_t next = i;
        while (next < text.size() && std::isspace(static_cast<unsigned char>(text[next]))) ++next;
        const Location at = where.shifted(static_cast<int>(start));
        if (next < text.size() && text[next] == '(') {
            if (!is_function(name)) throw Error(at, Diagnostic::unknown_function, name, function_list());
            if (!one_argument(text, next)) throw Error(at, Diagnostic::function_arity, name);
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
        e = (*reader_)(named);
    } catch (const std::exception& error) {
        throw Error(start, Diagnostic::cannot_parse, trimmed, error.what());
    }
    try {
        PutNumbers put(numbers, trimmed, start);
        e = put(e);
    } catch (const GiNaC::pole_error&) {  // a literal 1/0
        throw Error(start, Diagnostic::divides_by_zero_literally, trimmed);
    } catch (const std::domain_error&) {  // GiNaC's only one: 0^0
        throw Error(start, Diagnostic::zero_to_the_zero, trimmed);
    }
    check_value(e, trimmed, start);
    return e;
}

}  // namespace kingen::model
