#include "kingen/cli/commands.hpp"

#include "kingen/emit/print_contexts.hpp"
#include "kingen/model/build.hpp"
#include "kingen/model/to_runtime.hpp"

#include <kingen/rt/forward_kinematics.hpp>

#include <fmt/format.h>

#include <cstdlib>
#include <ostream>

namespace kingen::cli {
namespace {

double parse_number(const std::string& text, const std::string& what) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size()) throw Error(what + " '" + text + "' is not a number");
    return v;
}

std::vector<double> split_numbers(const std::string& text) {
    std::vector<double> out;
    if (text.empty()) return out;
    for (std::size_t start = 0;;) {
        const std::size_t comma = text.find(',', start);
        out.push_back(parse_number(text.substr(start, comma - start), "joint value"));
        if (comma == std::string::npos) return out;
        start = comma + 1;
    }
}

std::string row(const double* values, int n) {
    std::string s = "[";
    for (int i = 0; i < n; ++i) s += (i ? ", " : "") + emit::shortest(values[i]);
    return s + "]";
}

}  // namespace

int eval(const EvalOptions& o, std::ostream& out) {
    const model::Model m = model::load(o.spec);
    if (o.frame.empty() == o.point.empty()) throw Error("give exactly one of --frame and --point");
    std::map<std::string, double> overrides;
    for (const std::string& p : o.params) {
        const std::size_t eq = p.find('=');
        if (eq == std::string::npos) throw Error("--param takes name=value, not '" + p + "'");
        overrides[p.substr(0, eq)] = parse_number(p.substr(eq + 1), "parameter value");
    }
    const rt::Model runtime = model::to_runtime(m, model::parameter_values(m, overrides));
    const std::vector<double> values = split_numbers(o.q);
    if (static_cast<int>(values.size()) != m.dof())
        throw Error(fmt::format("chain '{}' has {} joints, --q gave {} values", m.name, m.dof(), values.size()));
    const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));

    if (!o.frame.empty()) {
        const int f = m.frame_index(o.frame);
        if (f < 0) throw Error("unknown frame '" + o.frame + "' in chain '" + m.name + "'");
        const Eigen::Matrix<double, 4, 4, Eigen::RowMajor> H = rt::pose(runtime, q, f);
        if (o.json) {
            out << fmt::format("{{\"frame\": \"{}\", \"pose\": [", o.frame);
            for (int i = 0; i < 4; ++i) out << (i ? ", " : "") << row(H.data() + 4 * i, 4);
            out << "]}\n";
        } else {
            out << fmt::format("H_world^{} =\n", o.frame);
            for (int i = 0; i < 4; ++i) out << "  " << row(H.data() + 4 * i, 4) << "\n";
        }
        return 0;
    }
    const int p = m.point_index(o.point);
    if (p < 0) throw Error("unknown point '" + o.point + "' in chain '" + m.name + "'");
    const Eigen::Vector3d x = rt::position(runtime, q, p);
    if (o.json) out << fmt::format("{{\"point\": \"{}\", \"position\": {}}}\n", o.point, row(x.data(), 3));
    else out << fmt::format("p_world^{} = {}\n", o.point, row(x.data(), 3));
    return 0;
}

}  // namespace kingen::cli
