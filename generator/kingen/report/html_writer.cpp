// Writes the report's blocks as HTML elements.
#include "kingen/report/html_writer.hpp"

#include "kingen/draw/svg_writer.hpp"
#include "kingen/emit/mathml_context.hpp"
#include "kingen/emit/matrix_format.hpp"
#include "kingen/emit/xml_text.hpp"

#include <fmt/format.h>

namespace kingen::report {
namespace {

using emit::xml_text;

const char* const style = R"(body { font-family: sans-serif; max-width: 1400px; margin: 1.5em auto; padding: 0 1em; color: #222; }
h1 { margin-bottom: 0.2em; }
table { border-collapse: collapse; margin: 0.4em 0 1em; }
th, td { border: 1px solid #ccc; padding: 0.15em 0.6em; text-align: left; font-size: 0.9em; }
th { background: #f2f2f2; }
figure { display: inline-block; margin: 0.4em; vertical-align: top; }
figure svg { max-width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { text-align: center; font-size: 0.9em; }
.formula { overflow-x: auto; overflow-y: hidden; margin: 0.6em 0; }
)";

struct BlockWriter {
    std::string& out;

    void operator()(const Paragraph& p) const { out += "<p>" + xml_text(p.text) + "</p>\n"; }

    void operator()(const Table& t) const {
        out += "<table>\n<thead><tr>";
        for (const std::string& h : t.header) out += "<th>" + xml_text(h) + "</th>";
        out += "</tr></thead>\n<tbody>\n";
        for (const std::vector<std::string>& row : t.rows) {
            out += "<tr>";
            for (const std::string& cell : row) out += "<td>" + xml_text(cell) + "</td>";
            out += "</tr>\n";
        }
        out += "</tbody>\n</table>\n";
    }

    void operator()(const Figure& f) const {
        out += "<figure>\n" + draw::to_svg(f.canvas, draw::view_name(f.view) + " view") + "<figcaption>" +
               xml_text(draw::view_name(f.view)) + " view</figcaption>\n</figure>\n";
    }

    void operator()(const Formula& f) const {
        std::string attributes = R"( class=")" + xml_text(f.kind) + R"(")";
        for (const auto& [name, value] : f.data) attributes += " " + name + R"(=")" + xml_text(value) + R"(")";
        const bool scalar = f.value.rows() == 1 && f.value.cols() == 1;
        const std::string body = scalar ? "<mrow>" + f.name.mathml + "<mo>=</mo>" + emit::to_mathml(f.value(0, 0)) + "</mrow>"
                                        : emit::format_matrix(f.name.mathml, f.value, emit::Format::mathml);
        out += R"(<div class="formula"><math xmlns="http://www.w3.org/1998/Math/MathML" display="block")" + attributes + ">" +
               body + "</math></div>\n";
    }
};

}  // namespace

std::string to_html(const Report& r) {
    std::string out = "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n";
    out += "<title>kingen report: " + xml_text(r.title) + "</title>\n<style>\n" + style + "</style>\n</head>\n<body>\n";
    out += "<h1>" + xml_text(r.title) + "</h1>\n";
    for (const std::string& line : r.lead) out += "<p>" + xml_text(line) + "</p>\n";
    const BlockWriter writer{out};
    for (const Section& s : r.sections) {
        out += "<section>\n<h2>" + xml_text(s.heading) + "</h2>\n";
        for (const Block& b : s.blocks) std::visit(writer, b);
        out += "</section>\n";
    }
    return out + "</body>\n</html>\n";
}

}  // namespace kingen::report
