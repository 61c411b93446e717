// Evaluates the MathML that kingen's MathML print context writes, read back with TinyXML: the test's own reading of
// the markup (identifiers with subscripts and Greek letters, mn, mfrac, msqrt, msup, function calls, + - and
// invisible times, parentheses), so that a formula can be compared with the runtime at any configuration.
#pragma once

#include "xml_support.hpp"

#include <Eigen/Core>

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace kingen::test {

class MathmlEvaluator {
public:
    // Symbol values by name (phi1, l1, R23, ...).
    explicit MathmlEvaluator(std::map<std::string, double> values) : values_(std::move(values)) {}

    // An expression element.
    double operator()(const TiXmlElement& e) const {
        const std::string tag = e.ValueStr();
        if (tag == "mn") return number(text(e));
        if (tag == "mi" || tag == "msub") return value(identifier(e));
        if (tag == "mrow" || tag == "msqrt" || tag == "mtd") {
            const double v = sequence(children(e));
            return tag == "msqrt" ? std::sqrt(v) : v;
        }
        const std::vector<const TiXmlElement*> parts = children(e);
        if (tag == "mfrac" && parts.size() == 2) return (*this)(*parts[0]) / (*this)(*parts[1]);
        if (tag == "msup" && parts.size() == 2) return std::pow((*this)(*parts[0]), (*this)(*parts[1]));
        throw std::runtime_error("unexpected MathML element <" + tag + ">");
    }

    // A <math> element of kingen's report: "name = value", value a scalar or a bracketed <mtable>.
    Eigen::MatrixXd formula(const TiXmlElement& math) const {
        const std::vector<const TiXmlElement*> top = children(math);
        if (top.size() != 1 || top[0]->ValueStr() != "mrow") throw std::runtime_error("a formula is one <mrow>");
        const std::vector<const TiXmlElement*> parts = children(*top[0]);
        std::size_t equals = 0;
        while (equals < parts.size() && !(parts[equals]->ValueStr() == "mo" && text(*parts[equals]) == "=")) ++equals;
        if (equals == parts.size()) throw std::runtime_error("a formula without '='");
        const std::vector<const TiXmlElement*> rhs(parts.begin() + static_cast<long>(equals) + 1, parts.end());
        const std::vector<const TiXmlElement*> tables =
            rhs.size() == 1 ? by_tag(*rhs[0], "mtable") : std::vector<const TiXmlElement*>{};
        if (tables.empty()) return Eigen::MatrixXd::Constant(1, 1, sequence(rhs));
        const std::vector<const TiXmlElement*> rows = children(*tables[0], "mtr");
        Eigen::MatrixXd m(rows.size(), children(*rows[0], "mtd").size());
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const std::vector<const TiXmlElement*> cells = children(*rows[i], "mtd");
            if (static_cast<Eigen::Index>(cells.size()) != m.cols()) throw std::runtime_error("a ragged <mtable>");
            for (std::size_t j = 0; j < cells.size(); ++j) m(i, j) = (*this)(*cells[j]);
        }
        return m;
    }

private:
    static std::string text(const TiXmlElement& e) { return e.GetText() ? e.GetText() : ""; }

    static double number(const std::string& s) {
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (s.empty() || *end != '\0') throw std::runtime_error("<mn>" + s + "</mn> is not a number");
        return v;
    }

    // The name an identifier stands for: <msub><mi>φ</mi><mn>1</mn></msub> is phi1.
    static std::string identifier(const TiXmlElement& e) {
        if (e.ValueStr() == "mi") return letter_name(text(e));
        const std::vector<const TiXmlElement*> parts = children(e);
        if (parts.size() != 2 || parts[0]->ValueStr() != "mi" || parts[1]->ValueStr() != "mn")
            throw std::runtime_error("an <msub> that is not an identifier with an index");
        return letter_name(text(*parts[0])) + text(*parts[1]);
    }

    static std::string letter_name(const std::string& s) {
        static const std::map<std::string, std::string> greek = {
            {"\u03b1", "alpha"}, {"\u03b2", "beta"}, {"\u03b3", "gamma"}, {"\u03b4", "delta"}, {"\u03b8", "theta"},
            {"\u03bb", "lambda"}, {"\u03bc", "mu"}, {"\u03c0", "pi"}, {"\u03c1", "rho"}, {"\u03c3", "sigma"},
            {"\u03c4", "tau"}, {"\u03c6", "phi"}, {"\u03c8", "psi"}, {"\u03c9", "omega"}};
        const auto found = greek.find(s);
        return found == greek.end() ? s : found->second;
    }

    double value(const std::string& name) const {
        if (name == "pi") return 3.141592653589793238462643383279502884;
        const auto found = values_.find(name);
        if (found == values_.end()) throw std::runtime_error("no value for the symbol '" + name + "'");
        return found->second;
    }

    static bool is_operator(const TiXmlElement* e, const char* op) { return e->ValueStr() == "mo" && text(*e) == op; }

    // expression := ['-'] term (('+' | '-') term)*; term := factor (times factor)*; factor := '-' factor | primary;
    // primary := '(' expression ')' | <mi>name</mi> function-application <mrow>(arguments)</mrow> | element.
    class Parser {
    public:
        Parser(const MathmlEvaluator& eval, const std::vector<const TiXmlElement*>& tokens) : eval_(eval), tokens_(tokens) {}

        double expression() {
            double v = term();
            while (at("+") || at("-")) {
                const bool minus = at("-");
                ++i_;
                v += minus ? -term() : term();
            }
            return v;
        }
        bool done() const { return i_ == tokens_.size(); }

    private:
        bool at(const char* op) const { return i_ < tokens_.size() && is_operator(tokens_[i_], op); }

        double term() {
            double v = factor();
            while (at("\u2062") || at("\u00b7")) {
                ++i_;
                v *= factor();
            }
            return v;
        }

        double factor() {
            if (at("-")) {
                ++i_;
                return -factor();
            }
            return primary();
        }

        double primary() {
            if (i_ >= tokens_.size()) throw std::runtime_error("an expression ends early");
            if (at("(")) {
                ++i_;
                const double v = expression();
                expect(")");
                return v;
            }
            const TiXmlElement* e = tokens_[i_++];
            if (e->ValueStr() == "mi" && at("\u2061") && i_ + 1 < tokens_.size()) {  // name, application, arguments
                i_ += 2;
                return call(text(*e), *tokens_[i_ - 1]);
            }
            if (e->ValueStr() == "mo") throw std::runtime_error("unexpected operator '" + text(*e) + "'");
            return eval_(*e);
        }

        // name(arguments): the arguments' <mrow> holds '(' a ',' b ')'.
        double call(const std::string& name, const TiXmlElement& group) {
            const std::vector<const TiXmlElement*> inner = children(group);
            if (inner.size() < 2 || !is_operator(inner.front(), "(") || !is_operator(inner.back(), ")"))
                throw std::runtime_error(name + "'s arguments are not in parentheses");
            std::vector<double> arguments;
            std::vector<const TiXmlElement*> current;
            for (std::size_t k = 1; k + 1 < inner.size(); ++k) {
                if (is_operator(inner[k], ",")) {
                    arguments.push_back(eval_.sequence(current));
                    current.clear();
                } else {
                    current.push_back(inner[k]);
                }
            }
            arguments.push_back(eval_.sequence(current));
            if (arguments.size() == 2 && name == "atan2") return std::atan2(arguments[0], arguments[1]);
            if (arguments.size() != 1) throw std::runtime_error(name + " with " + std::to_string(arguments.size()) + " arguments");
            const double a = arguments[0];
            if (name == "sin") return std::sin(a);
            if (name == "cos") return std::cos(a);
            if (name == "tan") return std::tan(a);
            if (name == "abs") return std::abs(a);
            throw std::runtime_error("unknown function " + name);
        }

        void expect(const char* op) {
            if (!at(op)) throw std::runtime_error(std::string("expected '") + op + "'");
            ++i_;
        }

        const MathmlEvaluator& eval_;
        const std::vector<const TiXmlElement*>& tokens_;
        std::size_t i_ = 0;
    };

    double sequence(const std::vector<const TiXmlElement*>& tokens) const {
        Parser p(*this, tokens);
        const double v = p.expression();
        if (!p.done()) throw std::runtime_error("tokens left after an expression");
        return v;
    }

    std::map<std::string, double> values_;
};

}  // namespace kingen::test
