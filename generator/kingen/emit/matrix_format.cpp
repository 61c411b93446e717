#include "kingen/emit/matrix_format.hpp"

#include "kingen/emit/mathml_context.hpp"
#include "kingen/emit/print_contexts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

namespace kingen::emit {
namespace {

// Wider entries than this are listed one per line rather than in a grid.
constexpr std::size_t grid_width = 32;

}  // namespace

std::string format_matrix(const std::string& title, const GiNaC::matrix& m, Format format) {
    const unsigned rows = m.rows(), cols = m.cols();
    std::vector<std::vector<std::string>> cells(rows, std::vector<std::string>(cols));
    std::size_t widest = 0;
    for (unsigned i = 0; i < rows; ++i)
        for (unsigned j = 0; j < cols; ++j) {
            cells[i][j] = format == Format::latex ? to_tex(m(i, j)) : format == Format::mathml ? to_mathml(m(i, j)) : to_text(m(i, j));
            widest = std::max(widest, cells[i][j].size());
        }
    std::string out;
    if (format == Format::latex) {
        out = title + " = \\begin{bmatrix}\n";
        for (unsigned i = 0; i < rows; ++i) {
            out += "  ";
            for (unsigned j = 0; j < cols; ++j) out += (j ? " & " : "") + cells[i][j];
            out += i + 1 < rows ? " \\\\\n" : "\n";
        }
        return out + "\\end{bmatrix}\n";
    }
    if (format == Format::mathml) {
        out = "<mrow>" + title + "<mo>=</mo><mrow><mo>[</mo><mtable>";
        for (unsigned i = 0; i < rows; ++i) {
            out += "\n<mtr>";
            for (unsigned j = 0; j < cols; ++j) out += "<mtd>" + cells[i][j] + "</mtd>";
            out += "</mtr>";
        }
        return out + "\n</mtable><mo>]</mo></mrow></mrow>";
    }
    if (widest > grid_width) {
        out = title + ":\n";
        for (unsigned i = 0; i < rows; ++i)
            for (unsigned j = 0; j < cols; ++j) out += fmt::format("  ({},{}) = {}\n", i + 1, j + 1, cells[i][j]);
        return out;
    }
    std::vector<std::size_t> width(cols, 0);
    for (unsigned j = 0; j < cols; ++j)
        for (unsigned i = 0; i < rows; ++i) width[j] = std::max(width[j], cells[i][j].size());
    out = title + " =\n";
    for (unsigned i = 0; i < rows; ++i) {
        out += "  [ ";
        for (unsigned j = 0; j < cols; ++j) out += fmt::format("{:<{}}", cells[i][j], width[j]) + (j + 1 < cols ? "  " : " ");
        out += "]\n";
    }
    return out;
}

}  // namespace kingen::emit
