// Writes the report's blocks as LaTeX.
#include "kingen/report/latex_writer.hpp"

#include "kingen/draw/tikz_writer.hpp"
#include "kingen/emit/matrix_format.hpp"
#include "kingen/emit/print_contexts.hpp"
#include "kingen/emit/tex_text.hpp"

namespace kingen::report {
namespace {

using emit::tex_text;

const char* const preamble = R"(\documentclass[a4paper]{article}
\usepackage[T1]{fontenc}
\usepackage[utf8]{inputenc}
\usepackage{amsmath}
\usepackage{graphicx}
\usepackage{tikz}
\usepackage[margin=2.5cm]{geometry}
\allowdisplaybreaks
)";

struct BlockWriter {
    std::string& out;

    void operator()(const Paragraph& p) const { out += tex_text(p.text) + "\n\n"; }

    void operator()(const Table& t) const {
        out += "\\begin{center}\\small\n\\begin{tabular}{" + std::string(t.header.size(), 'l') + "}\n";
        for (std::size_t i = 0; i < t.header.size(); ++i) out += (i ? " & " : "") + ("\\textbf{" + tex_text(t.header[i]) + "}");
        out += " \\\\\n\\hline\n";
        for (const std::vector<std::string>& row : t.rows) {
            for (std::size_t i = 0; i < row.size(); ++i) out += (i ? " & " : "") + tex_text(row[i]);
            out += " \\\\\n";
        }
        out += "\\end{tabular}\n\\end{center}\n\n";
    }

    void operator()(const Figure& f) const {
        out += "\\begin{center}\n" + draw::to_tikz(f.canvas) + "\n" + tex_text(draw::view_name(f.view)) + " view\n\\end{center}\n\n";
    }

    // Shrunk to the line width only where wider (\width is the formula's natural width inside \resizebox).
    void operator()(const Formula& f) const {
        const bool scalar = f.value.rows() == 1 && f.value.cols() == 1;
        const std::string body = scalar ? f.name.latex + " = " + emit::to_tex(f.value(0, 0)) + "\n"
                                        : emit::format_matrix(f.name.latex, f.value, emit::Format::latex);
        out += "\\[\n\\resizebox{\\ifdim\\width>\\linewidth\\linewidth\\else\\width\\fi}{!}{$\\displaystyle\n" + body + "$}\n\\]\n\n";
    }
};

}  // namespace

std::string to_latex(const Report& r) {
    std::string out = preamble;
    out += "\\title{" + tex_text(r.title) + "}\n\\date{}\n\\begin{document}\n\\maketitle\n\n";
    for (const std::string& line : r.lead) out += tex_text(line) + "\n\n";
    const BlockWriter writer{out};
    for (const Section& s : r.sections) {
        out += "\\section*{" + tex_text(s.heading) + "}\n\n";
        for (const Block& b : s.blocks) std::visit(writer, b);
    }
    return out + "\\end{document}\n";
}

}  // namespace kingen::report
