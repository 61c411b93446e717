// What `kingen report` shows, independent of the format it is written in: sections of paragraphs, tables, drawings
// and formulas (symbolic matrices with their names), built by build_report and written by html_writer (MathML) or
// latex_writer.
#pragma once

#include "kingen/draw/canvas.hpp"
#include "kingen/draw/view.hpp"
#include "kingen/emit/printed_poses.hpp"

#include <ginac/ginac.h>

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace kingen::report {

// A formula's name in each format.
struct Name {
    std::string text, latex, mathml;
};
Name name(const emit::Title& title);  // H_world^F, through emit::written

struct Table {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;  // plain text cells
};

struct Figure {
    draw::View view;
    draw::Canvas canvas;
};

// name = value, value a matrix or (1 × 1) a scalar. `kind` and `data` say what it is (the HTML's class and data-*
// attributes: pose, position, jacobian, determinant, constraints, constraint-jacobian, rotation, inverse, ...).
struct Formula {
    std::string kind;
    std::vector<std::pair<std::string, std::string>> data;
    Name name;
    GiNaC::matrix value;
    // A pose too large for its closed form: {pose, first, second} with pose = first · second, value the second.
    std::optional<std::array<Name, 3>> product;
};

struct Paragraph {
    std::string text;
};

using Block = std::variant<Paragraph, Table, Figure, Formula>;

struct Section {
    std::string heading;
    std::vector<Block> blocks;
};

struct Report {
    std::string title;             // the chain's name
    std::vector<std::string> lead;  // description, source, kingen version, dof
    std::vector<Section> sections;
};

}  // namespace kingen::report
