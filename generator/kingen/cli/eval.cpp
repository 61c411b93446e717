// `kingen eval`: a pose, position or Jacobian evaluated numerically by the runtime, as text or JSON.
#include "kingen/cli/commands.hpp"

#include "kingen/cli/joint_values.hpp"
#include "kingen/emit/print_contexts.hpp"
#include "kingen/model/to_runtime.hpp"

#include <kingen/rt/forward_kinematics.hpp>
#include <kingen/rt/jacobian.hpp>

#include <fmt/format.h>

#include <iostream>
#include <memory>

namespace kingen::cli {
namespace {

struct EvalOptions {
    Input input;
    std::string frame, point;          // exactly one of them
    bool jacobian = false;             // the Jacobian of the frame or point instead of its pose
    std::string q;                     // "v1,v2,..."
    std::vector<std::string> params;   // "name=value"
    bool json = false;
};

std::string row(const double* values, int n) {
    std::string s = "[";
    for (int i = 0; i < n; ++i) s += (i ? ", " : "") + emit::shortest(values[i]);
    return s + "]";
}

// Rows of a row-major matrix as JSON arrays, or as indented text lines.
std::string rows(const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>& m, bool json) {
    std::string s;
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
        const std::string r = row(m.data() + i * m.cols(), static_cast<int>(m.cols()));
        s += json ? (i ? ", " : "") + r : "  " + r + "\n";
    }
    return json ? "[" + s + "]" : s;
}

int eval(const EvalOptions& o, std::ostream& out) {
    const model::Model m = load(o.input);
    if (o.frame.empty() == o.point.empty()) throw Error("give exactly one of --frame and --point");
    const int frame = o.frame.empty() ? -1 : m.frame_index(o.frame);
    const int point = o.point.empty() ? -1 : m.point_index(o.point);
    if (!o.frame.empty() && frame < 0) throw Error("unknown frame '" + o.frame + "' in chain '" + m.name + "'");
    if (!o.point.empty() && point < 0) throw Error("unknown point '" + o.point + "' in chain '" + m.name + "'");
    std::map<std::string, double> overrides;
    for (const std::string& p : o.params) {
        const std::size_t eq = p.find('=');
        if (eq == std::string::npos) throw Error("--param takes name=value, not '" + p + "'");
        overrides[p.substr(0, eq)] = parse_number(p.substr(eq + 1), "parameter value");
    }
    const rt::Model runtime = model::to_runtime(m, model::parameter_values(m, overrides));
    const Eigen::VectorXd q = joint_vector(o.q, m);
    const std::string& name = frame >= 0 ? o.frame : o.point;
    const std::string key = frame >= 0 ? "frame" : "point";

    if (o.jacobian) {
        if (m.dof() == 0) throw Error("chain '" + m.name + "' has no joints, so no Jacobian");
        const rt::Jacobian J = frame >= 0 ? rt::jacobian(runtime, q, frame) : rt::point_jacobian(runtime, q, point);
        if (o.json) out << fmt::format("{{\"{}\": \"{}\", \"jacobian\": {}}}\n", key, name, rows(J, true));
        else out << fmt::format("J_world^{} =\n{}", name, rows(J, false));
        return 0;
    }
    if (frame >= 0) {
        const Eigen::Matrix4d H = rt::pose(runtime, q, frame);
        if (o.json) out << fmt::format("{{\"frame\": \"{}\", \"pose\": {}}}\n", name, rows(H, true));
        else out << fmt::format("H_world^{} =\n{}", name, rows(H, false));
        return 0;
    }
    const Eigen::Vector3d x = rt::position(runtime, q, point);
    if (o.json) out << fmt::format("{{\"point\": \"{}\", \"position\": {}}}\n", name, row(x.data(), 3));
    else out << fmt::format("p_world^{} = {}\n", name, row(x.data(), 3));
    return 0;
}

}  // namespace

void add_eval(CLI::App& app, int& exit_code) {
    const auto o = std::make_shared<EvalOptions>();
    CLI::App* command = app.add_subcommand("eval", "evaluate numerically with the runtime (not generated code)");
    add_input(*command, o->input);
    command->add_option("--frame", o->frame, "frame F: print H_world^F");
    command->add_option("--point", o->point, "point P: print its world position");
    command->add_option("--q", o->q, "joint values v1,v2,... in spec order");
    command->add_option("--param", o->params, "override a parameter: name=value (repeatable)");
    command->add_flag("--jacobian", o->jacobian, "print the geometric Jacobian (world coordinates) instead");
    command->add_flag("--json", o->json, "print JSON");
    command->callback([o, &exit_code] { exit_code = eval(*o, std::cout); });
}

}  // namespace kingen::cli
