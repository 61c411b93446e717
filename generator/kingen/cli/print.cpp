#include "kingen/cli/commands.hpp"

#include "kingen/derive/closed_form.hpp"
#include "kingen/emit/abbreviations.hpp"
#include "kingen/emit/matrix_format.hpp"
#include "kingen/model/build.hpp"

#include <ostream>

namespace kingen::cli {
namespace {

int frame_or_throw(const model::Model& m, const std::string& name) {
    const int f = m.frame_index(name);
    if (f < 0) throw Error("unknown frame '" + name + "' in chain '" + m.name + "'");
    return f;
}

std::string title(const std::string& symbol, const std::string& lower, const std::string& upper, emit::Format format) {
    if (format == emit::Format::latex) return symbol + "_{\\mathrm{" + lower + "}}^{\\mathrm{" + upper + "}}";
    return symbol + "_" + lower + "^" + upper;
}

std::string escape_tex(std::string s) {
    for (std::size_t i = 0; (i = s.find('_', i)) != std::string::npos; i += 2) s.replace(i, 1, "\\_");
    return s;
}

}  // namespace

int print(const PrintOptions& o, std::ostream& out) {
    if (o.format != "text" && o.format != "latex") throw Error("--format must be 'text' or 'latex', not '" + o.format + "'");
    const emit::Format format = o.format == "latex" ? emit::Format::latex : emit::Format::text;
    const model::Model m = model::load(o.spec);
    const int from = frame_or_throw(m, o.from);

    std::vector<int> frames;
    for (const std::string& name : o.frames) frames.push_back(frame_or_throw(m, name));
    const bool all = frames.empty();
    if (all)
        for (int f = 1; f < static_cast<int>(m.frames.size()); ++f) frames.push_back(f);

    // Titles and matrices first: abbreviations are named over everything that is printed.
    std::vector<std::pair<std::string, GiNaC::matrix>> items;
    const auto tex = [&](const std::string& s) { return format == emit::Format::latex ? escape_tex(s) : s; };
    for (int f : frames)
        items.emplace_back(title("H", tex(o.from), tex(m.frames[f].name), format),
                           from == 0 ? derive::closed_form_pose(m, f) : derive::closed_form_pose(m, from, f));
    if (all && from == 0)
        for (int p = 0; p < static_cast<int>(m.points.size()); ++p)
            items.emplace_back(title("p", "world", tex(m.points[p].name), format), derive::closed_form_position(m, p));

    emit::Abbreviations abbreviations;
    if (o.abbreviate) {
        std::vector<GiNaC::ex> entries;
        for (const auto& [name, matrix] : items)
            for (unsigned i = 0; i < matrix.nops(); ++i) entries.push_back(matrix.op(i));
        abbreviations = emit::abbreviate(entries);
        for (auto& [name, matrix] : items) matrix = GiNaC::ex_to<GiNaC::matrix>(matrix.subs(abbreviations.symbols));
    }
    for (std::size_t i = 0; i < items.size(); ++i)
        out << (i ? "\n" : "") << emit::format_matrix(items[i].first, items[i].second, format);
    if (o.abbreviate && !abbreviations.functions.empty()) {
        const bool tex = format == emit::Format::latex;
        out << (tex ? "\nwhere\n\\begin{aligned}\n" : "\nwhere\n");
        for (const std::string& line : emit::legend(abbreviations, tex)) out << "  " << line << (tex ? " \\\\\n" : "\n");
        if (tex) out << "\\end{aligned}\n";
    }
    return 0;
}

}  // namespace kingen::cli
