// Parses the spec's expressions with GiNaC's parser: numbers, names, pi, + - * / ^, sqrt, sin, cos and deg.
#pragma once

#include "kingen/spec/ast.hpp"

#include <ginac/ginac.h>

namespace kingen::model {

class ExpressionParser {
public:
    // `symbols` maps every name an expression may use (parameters, joints) to its symbol.
    explicit ExpressionParser(GiNaC::symtab symbols);

    // Exact result: "pi/2" and "deg(90)" both give Pi/2. Throws kingen::Error at the offending column.
    GiNaC::ex parse(const std::string& text, const Location& where) const;
    GiNaC::ex parse(const spec::Text& text) const { return parse(text.value, text.where); }

private:
    GiNaC::symtab symbols_;
};

// Names an expression can use that are not the user's: reserved for spec names.
bool is_expression_builtin(const std::string& name);

}  // namespace kingen::model
