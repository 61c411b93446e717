// Parses the spec's expressions with GiNaC's parser: numbers, names, pi, + - * / ^, sqrt, sin, cos and deg.
#pragma once

#include "kingen/spec/ast.hpp"

#include <ginac/ginac.h>

#include <memory>

namespace kingen::model {

class ExpressionParser {
public:
    // `symbols` maps every name an expression may use (parameters, joints) to its symbol; `defaults` gives
    // each parameter among them its default value (the others are free, like joints).
    explicit ExpressionParser(GiNaC::symtab symbols, GiNaC::exmap defaults = {});

    // Exact result: "pi/2" and "deg(90)" both give Pi/2. Throws kingen::Error at the offending column, and at
    // the expression when, with the parameters at their defaults, it is not a finite real number (for every
    // value of the joints, where they enter affinely; joint usage reports the others).
    GiNaC::ex parse(const std::string& text, const Location& where) const;
    GiNaC::ex parse(const spec::Text& text) const { return parse(text.value, text.where); }

    // `e` with the parameters at their defaults.
    GiNaC::ex at_defaults(const GiNaC::ex& e) const { return e.subs(defaults_); }

private:
    void check_value(const GiNaC::ex& e, const std::string& text, const Location& where) const;

    GiNaC::symtab symbols_;
    GiNaC::exmap defaults_;
    // Made once: a parser copies its symbol table, which holds every joint and parameter. Strict, so parsing
    // adds no symbols to it.
    std::shared_ptr<GiNaC::parser> reader_;
};

// Names an expression can use that are not the user's: reserved for spec names.
bool is_expression_builtin(const std::string& name);

}  // namespace kingen::model
