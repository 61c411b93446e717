// Assembles the report's sections from the closed forms `kingen print` shows, bounded alike, and the kernels
// `kingen generate` writes.
#include "kingen/report/build_report.hpp"

#include "kingen/derive/closed_form.hpp"
#include "kingen/derive/kernels.hpp"
#include "kingen/derive/orientation.hpp"
#include "kingen/draw/chain_drawing.hpp"
#include "kingen/emit/mathml_context.hpp"
#include "kingen/emit/print_contexts.hpp"
#include "kingen/emit/rotation_symbols.hpp"
#include "kingen/model/to_runtime.hpp"
#include "kingen/opt/kernel_counts.hpp"
#include "kingen/report/facts.hpp"
#include "kingen/report/singular_set.hpp"
#include "kingen/symbolic/print_text.hpp"
#include "kingen/version.hpp"

#include <fmt/format.h>

namespace kingen::report {
namespace {

// The name of an expression written out in each format (a factor of the singular set, an angle).
Name expression_name(const GiNaC::ex& e) { return {symbolic::to_text(e), emit::to_tex(e), emit::to_mathml(e)}; }

GiNaC::matrix scalar(const GiNaC::ex& e) { return GiNaC::matrix(1, 1, GiNaC::lst{e}); }

std::size_t nodes(const GiNaC::ex& e) {
    std::size_t n = 1;
    for (std::size_t i = 0; i < e.nops(); ++i) n += nodes(e.op(i));
    return n;
}

std::size_t largest_entry(const GiNaC::matrix& m) {
    std::size_t largest = 0;
    for (unsigned i = 0; i < m.nops(); ++i) largest = std::max(largest, nodes(m.op(i)));
    return largest;
}

Section drawings(const model::Model& m) {
    Section s{"Drawings", {Paragraph{"At q = 0; x red, y green, z blue; revolute joints as arc arrows (positive sense), "
                                     "prismatic joints as double arrows, loop closures dashed."}}};
    const rt::Model runtime = model::to_runtime(m, model::parameter_values(m));
    for (draw::View v : report_views)
        s.blocks.push_back(Figure{v, draw::draw_chain(runtime, {Eigen::VectorXd::Zero(m.dof())}, v, m.name)});
    return s;
}

Section structure(const spec::Spec& spec, const model::Model& m) {
    Section s{"Joints, parameters and frames", {}};
    if (m.dof() > 0) s.blocks.push_back(joints_table(m));
    if (!m.mimics.empty()) s.blocks.push_back(mimic_table(m));
    if (!m.parameters.empty()) s.blocks.push_back(parameters_table(m));
    for (Block& b : dh_tables(spec)) s.blocks.push_back(std::move(b));
    s.blocks.push_back(frames_table(m));
    if (!m.points.empty()) s.blocks.push_back(points_table(m));
    if (!m.loops.empty()) s.blocks.push_back(loops_table(m));
    return s;
}

// Poses in closed form; also which frames were too large, whose Jacobians are left out.
Section poses(const model::Model& m, std::vector<bool>& too_large) {
    Section s{"Poses", {}};
    std::vector<int> frames;
    for (int f = 1; f < static_cast<int>(m.frames.size()); ++f) frames.push_back(f);
    too_large.assign(m.frames.size(), false);
    for (const emit::PrintedPose& p : emit::printed_poses(m, 0, frames, true)) {
        const bool position = p.title.symbol == "p";
        Formula f{position ? "position" : "pose", {{position ? "data-point" : "data-frame", p.title.upper}}, name(p.title), p.matrix, std::nullopt};
        if (p.product) {
            const std::array<emit::Title, 3>& t = *p.product;
            f.kind += "-factor";
            f.data = {{"data-from", p.title.lower}, {position ? "data-point" : "data-frame", p.title.upper}};
            f.product = std::array<Name, 3>{name(t[0]), name(t[1]), name(t[2])};
            s.blocks.push_back(Paragraph{name(t[0]).text + " = " + name(t[1]).text + " · " + name(t[2]).text + ": " +
                                         emit::product_reason() + "."});
            if (!position) too_large[static_cast<std::size_t>(m.frame_index(t[0].upper))] = true;
        }
        s.blocks.push_back(std::move(f));
    }
    return s;
}

void singular_set(Section& s, const GiNaC::ex& det, const model::Model& m, const std::string& target) {
    if (det.is_zero()) {
        s.blocks.push_back(Paragraph{"det J vanishes identically: " + target + " is singular everywhere."});
        return;
    }
    const std::vector<GiNaC::ex> factors = singular_factors(det, derive::joint_symbols(m));
    if (factors.empty()) {
        s.blocks.push_back(Paragraph{"det J does not depend on the joints: " + target + " is never singular."});
        return;
    }
    s.blocks.push_back(Paragraph{"Singular where any of these vanishes:"});
    for (const GiNaC::ex& f : factors)
        s.blocks.push_back(Formula{"singular-factor", {{"data-target", target}}, expression_name(f), scalar(0), std::nullopt});
}

Section jacobians(const model::Model& m, const std::vector<bool>& too_large) {
    Section s{"Jacobians", {Paragraph{"J = [J_v; J_ω], 6 × dof, in world coordinates (formula collection 5.4); det J of J "
                                      "when it is square, else of the rows of J_v that are not identically zero."}}};
    for (const model::Target& t : m.jacobians) {
        const std::string& target = m.name_of(t);
        if (too_large[static_cast<std::size_t>(m.frame_of(t))]) {
            s.blocks.push_back(Paragraph{"J of " + target + " is left out: its pose's " + emit::product_reason() + "."});
            continue;
        }
        const GiNaC::matrix J = derive::closed_form_jacobian(m, t, false);
        const Name J_name = name({"J", "world", target});
        s.blocks.push_back(Formula{"jacobian", {{"data-target", target}}, J_name, J, std::nullopt});
        GiNaC::ex det;
        try {
            det = derive::closed_form_determinant(J, derive::joint_symbols(m));
        } catch (const Error& e) {
            s.blocks.push_back(Paragraph{"No det J for " + target + ": " + e.message()});
            continue;
        }
        const Name det_name{"det " + J_name.text, "\\det " + J_name.latex, "<mi>det</mi><mo>&#x2061;</mo>" + J_name.mathml};
        s.blocks.push_back(Formula{"determinant", {{"data-target", target}}, det_name, scalar(det), std::nullopt});
        singular_set(s, det, m, target);
    }
    return s;
}

Section loops(const model::Model& m) {
    Section s{"Loop constraints", {Paragraph{"Φ(q) = 0 closes the loops; Φ_q = ∂Φ/∂q."}}};
    const GiNaC::matrix phi = derive::closed_form_constraints(m);
    s.blocks.push_back(Formula{"constraints", {}, {"Phi", "\\Phi", "<mi>&#x3a6;</mi>"}, phi, std::nullopt});
    // Differentiating and contracting large closed forms takes long (the delta's Φ_q: 15 s); generated kernels
    // differentiate straight-line code instead.
    if (largest_entry(phi) > derive::print_size_bound) {
        s.blocks.push_back(Paragraph{fmt::format("Φ_q is left out: an entry of Φ exceeds {} expression nodes (kingen print "
                                                 "--loops prints it).", derive::print_size_bound)});
        return s;
    }
    s.blocks.push_back(Formula{"constraint-jacobian", {}, {"Phi_q", "\\Phi_{q}", "<msub><mi>&#x3a6;</mi><mi>q</mi></msub>"},
                               derive::closed_form_constraint_jacobian(m, phi), std::nullopt});
    return s;
}

Section orientations(const model::Model& m) {
    Section s{"Orientations", {Paragraph{"The inverse formulas take the angles out of R = [R11 R12 R13; R21 R22 R23; R31 R32 "
                                         "R33], the frame's rotation in world coordinates (Lösung 2.2, 2.3)."}}};
    const GiNaC::matrix R = emit::rotation_entries();
    for (const model::OrientationOutput& o : m.orientations) {
        const std::string& frame = m.frames[o.frame].name;
        const std::string as = model::to_string(o.as);
        if (!o.as.angles()) {
            s.blocks.push_back(Paragraph{"Frame " + frame + " as " + as + ": from R by Shepperd's method (w ≥ 0); kingen print "
                                         "--rotation " + frame + " --as " + as + " prints its formulas."});
            continue;
        }
        const std::vector<std::string> components = derive::components(o.as);
        std::vector<GiNaC::ex> angles;
        for (const std::string& c : components) angles.push_back(emit::angle_symbol(c));
        const std::string product = derive::product_text(o.as);
        s.blocks.push_back(Paragraph{"Frame " + frame + " as " + as + ": R = " + product + ","});
        s.blocks.push_back(Formula{"rotation", {{"data-frame", frame}, {"data-as", as}}, {"R", "R", "<mi>R</mi>"},
                                   derive::orientation_product(o.as, angles), std::nullopt});
        const derive::Inverse inv = derive::inverse(o.as, R);
        s.blocks.push_back(Paragraph{"and back:"});
        for (std::size_t c = 0; c < components.size(); ++c)
            s.blocks.push_back(Formula{"inverse", {{"data-frame", frame}, {"data-as", as}, {"data-component", components[c]}},
                                       expression_name(angles[c]), scalar(inv.regular[c]), std::nullopt});
        if (inv.singular.empty()) continue;
        s.blocks.push_back(Paragraph{"Singular where " + inv.singular_set + ":"});
        for (std::size_t c = 0; c < components.size(); ++c)
            s.blocks.push_back(Formula{"inverse-singular", {{"data-frame", frame}, {"data-as", as}, {"data-component", components[c]}},
                                       expression_name(angles[c]), scalar(inv.singular[c]), std::nullopt});
    }
    return s;
}

Section kernels(const model::Model& m) {
    Section s{"Generated kernels", {Paragraph{"The operations of every kernel kingen generate writes, after the opt passes "
                                              "(kingen stats)."}}};
    Table t{{"kernel", "add", "mul", "div", "sincos", "sin", "cos", "sqrt", "atan2", "select", "temporaries"}, {}};
    for (const auto& [kernel, n] : opt::kernel_counts(m)) {
        std::vector<std::string> row{kernel};
        for (int v : {n.add, n.mul, n.div, n.sincos, n.sin, n.cos, n.sqrt, n.atan2, n.select, n.temporaries}) row.push_back(std::to_string(v));
        t.rows.push_back(std::move(row));
    }
    s.blocks.push_back(std::move(t));
    return s;
}

}  // namespace

Name name(const emit::Title& t) {
    return {emit::written(t, emit::Format::text), emit::written(t, emit::Format::latex), emit::written(t, emit::Format::mathml)};
}

Report build_report(const spec::Spec& spec, const model::Model& m) {
    Report r{m.name, {}, {}};
    if (!m.description.empty()) r.lead.push_back(m.description);
    r.lead.push_back(fmt::format("{} joints, {} frames besides world, {} points, {} loops. From {}; kingen {}.", m.dof(),
                                 m.frames.size() - 1, m.points.size(), m.loops.size(), m.source, version));
    r.sections.push_back(drawings(m));
    r.sections.push_back(structure(spec, m));
    std::vector<bool> too_large;
    r.sections.push_back(poses(m, too_large));
    if (m.dof() > 0 && !m.jacobians.empty()) r.sections.push_back(jacobians(m, too_large));
    if (!m.loops.empty()) r.sections.push_back(loops(m));
    if (!m.orientations.empty()) r.sections.push_back(orientations(m));
    r.sections.push_back(kernels(m));
    return r;
}

}  // namespace kingen::report
