// `kingen report`: one self-contained document about the chain, HTML with MathML (report.html) or LaTeX (report.tex).
#include "kingen/cli/commands.hpp"

#include "kingen/emit/write_files.hpp"
#include "kingen/model/build.hpp"
#include "kingen/report/build_report.hpp"
#include "kingen/report/html_writer.hpp"
#include "kingen/report/latex_writer.hpp"

#include <filesystem>
#include <iostream>
#include <memory>

namespace kingen::cli {
namespace {

struct ReportOptions {
    Input input;
    std::string output;  // *.html or *.tex
};

int report_command(const ReportOptions& o, std::ostream& out) {
    const std::string extension = std::filesystem::path(o.output).extension().string();
    const bool html = extension == ".html" || extension == ".htm";
    if (!html && extension != ".tex") throw Error("-o: the report is written as .html or .tex, not '" + o.output + "'");
    const spec::Spec s = read(o.input);
    const model::Model m = model::build(s);
    const report::Report r = report::build_report(s, m);
    emit::write_files({{o.output, html ? report::to_html(r) : report::to_latex(r)}});
    out << "wrote " << o.output << "\n";
    return 0;
}

}  // namespace

void add_report(CLI::App& app, int& exit_code) {
    const auto o = std::make_shared<ReportOptions>();
    CLI::App* command = app.add_subcommand("report", "write a report of the chain: drawings, symbolic matrices, kernel costs");
    add_input(*command, o->input);
    command->add_option("-o,--output", o->output, "report.html (self-contained, MathML) or report.tex (LaTeX)")->required();
    command->callback([o, &exit_code] { exit_code = report_command(*o, std::cout); });
}

}  // namespace kingen::cli
