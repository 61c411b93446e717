// The tables of joints, parameters, DH rows, frames, points and loops, in plain text cells.
#include "kingen/report/facts.hpp"

#include "kingen/symbolic/print_text.hpp"

#include <array>

namespace kingen::report {
namespace {

using symbolic::to_text;

std::string optional_text(const std::optional<spec::Text>& t) { return t ? t->value : ""; }

std::string vector_text(const model::Vec3& v) { return "(" + to_text(v[0]) + ", " + to_text(v[1]) + ", " + to_text(v[2]) + ")"; }

std::string end_text(const model::Model& m, const model::Target& t) {
    return (t.kind == model::Target::Kind::frame ? "frame " : "point ") + m.name_of(t);
}

}  // namespace

std::string motion_text(const model::Motion& motion) {
    const bool rotation = motion.kind == model::Motion::Kind::rotation;
    static const std::array<const char*, 3> axes = {"x", "y", "z"};
    for (std::size_t a = 0; a < 3; ++a)
        if (motion.axis[a].is_equal(1) && motion.axis[(a + 1) % 3].is_zero() && motion.axis[(a + 2) % 3].is_zero())
            return std::string(rotation ? "R" : "T") + axes[a] + "(" + to_text(motion.amount) + ")";
    return std::string(rotation ? "Rot(" : "Tu(") + to_text(motion.axis[0]) + ", " + to_text(motion.axis[1]) + ", " +
           to_text(motion.axis[2]) + ", " + to_text(motion.amount) + ")";
}

Table joints_table(const model::Model& m) {
    Table t{{"q", "joint", "type", "lower", "upper", "|velocity|", "name in the robot description"}, {}};
    for (std::size_t i = 0; i < m.joints.size(); ++i) {
        const model::Joint& j = m.joints[i];
        t.rows.push_back({"q[" + std::to_string(i) + "]", j.name, j.type == model::Joint::Type::revolute ? "revolute" : "prismatic",
                          j.limits ? to_text(j.limits->first) : "", j.limits ? to_text(j.limits->second) : "",
                          j.velocity_limit ? to_text(*j.velocity_limit) : "", j.original_name == j.name ? "" : j.original_name});
    }
    return t;
}

Table mimic_table(const model::Model& m) {
    Table t{{"mimic joint", "follows", "multiplier", "offset"}, {}};
    for (const model::Mimic& mimic : m.mimics)
        t.rows.push_back({mimic.name, m.joints[mimic.master].name, to_text(mimic.multiplier), to_text(mimic.offset)});
    return t;
}

Table parameters_table(const model::Model& m) {
    Table t{{"parameter", "value", "in generated code"}, {}};
    for (const model::Parameter& p : m.parameters)
        t.rows.push_back({p.name, to_text(p.value), p.fixed ? "fixed (folded)" : "Params member"});
    return t;
}

std::vector<Block> dh_tables(const spec::Spec& s) {
    std::vector<Block> out;
    for (const spec::DhTable& dh : s.dh) {
        out.push_back(Paragraph{"DH table, " + dh.convention.value + " convention, on frame " + dh.parent.value +
                                (dh.tool ? "; tool frame " + dh.tool->name.value + ": " + dh.tool->transform.value : "")});
        Table t{{"row", "frame", "joint", "type", "theta", "d", "a", "alpha", "offset"}, {}};
        for (std::size_t i = 0; i < dh.rows.size(); ++i) {
            const spec::DhRow& r = dh.rows[i];
            t.rows.push_back({std::to_string(i + 1), optional_text(r.frame), optional_text(r.joint), optional_text(r.type),
                              optional_text(r.theta), optional_text(r.d), optional_text(r.a), optional_text(r.alpha),
                              optional_text(r.offset)});
        }
        out.push_back(std::move(t));
    }
    return out;
}

Table frames_table(const model::Model& m) {
    Table t{{"frame", "parent", "transform from the parent"}, {}};
    for (std::size_t f = 1; f < m.frames.size(); ++f) {
        std::string transform;
        for (const model::Motion& motion : m.frames[f].motions)
            if (!motion.amount.is_zero()) transform += (transform.empty() ? "" : " ") + motion_text(motion);
        t.rows.push_back({m.frames[f].name, m.frames[m.frames[f].parent].name, transform.empty() ? "identity" : transform});
    }
    return t;
}

Table points_table(const model::Model& m) {
    Table t{{"point", "frame", "at"}, {}};
    for (const model::Point& p : m.points) t.rows.push_back({p.name, m.frames[p.frame].name, vector_text(p.at)});
    return t;
}

Table loops_table(const model::Model& m) {
    Table t{{"loop", "from", "to", "in frame", "rows"}, {}};
    static const std::array<const char*, 6> components = {"x", "y", "z", "rx", "ry", "rz"};
    for (const model::Loop& l : m.loops) {
        std::string rows;
        for (int c : l.components) rows += (rows.empty() ? "" : " ") + std::string(components[c]);
        t.rows.push_back({l.name, end_text(m, l.a), end_text(m, l.b), m.frames[l.expressed_in].name, rows});
    }
    return t;
}

}  // namespace kingen::report
