#include "kingen/model/to_runtime.hpp"

#include "kingen/model/affine.hpp"
#include "kingen/symbolic/is_a.hpp"
#include "kingen/symbolic/print_text.hpp"

#include <cmath>

namespace kingen::model {
namespace {

// The builder checked every expression at the parameters' defaults; other values (eval --param) can still fail.
double number(const GiNaC::ex& e, const GiNaC::exmap& parameters) {
    const auto fail = [&] {
        return Error("with the given parameter values, the spec expression " + symbolic::to_text(e) + " is not a finite real number");
    };
    GiNaC::ex value;
    try {
        value = e.subs(parameters).evalf();
    } catch (const GiNaC::pole_error&) {
        throw fail();
    }
    if (!symbolic::is_a<GiNaC::numeric>(value) || !GiNaC::ex_to<GiNaC::numeric>(value).is_real()) throw fail();
    const double number = GiNaC::ex_to<GiNaC::numeric>(value).to_double();
    if (!std::isfinite(number)) throw fail();
    return number;
}

}  // namespace

GiNaC::exmap parameter_values(const Model& model, const std::map<std::string, double>& overrides) {
    GiNaC::exmap values = model.parameter_values();
    for (const auto& [name, value] : overrides) {
        bool found = false;
        for (const Parameter& p : model.parameters)
            if (p.name == name) {
                values[p.symbol] = value;
                found = true;
            }
        if (!found) throw Error("unknown parameter '" + name + "'");
    }
    return values;
}

rt::Model to_runtime(const Model& model, const GiNaC::exmap& parameters) {
    rt::Model out;
    for (const Joint& j : model.joints) out.joint_names.push_back(j.name);
    for (const Frame& f : model.frames) {
        rt::Frame frame{f.name, f.parent, {}};
        for (const Motion& m : f.motions) {
            rt::Motion motion;
            motion.kind = m.kind == Motion::Kind::rotation ? rt::Motion::Kind::rotation : rt::Motion::Kind::translation;
            for (int k = 0; k < 3; ++k) motion.axis[k] = number(m.axis[k], parameters);
            motion.axis.normalize();
            const AffineForm form = affine_form(m.amount, model.joints);
            motion.amount.constant = number(form.constant, parameters);
            for (const auto& [joint, coefficient] : form.terms)
                motion.amount.terms.emplace_back(joint, number(coefficient, parameters));
            frame.motions.push_back(motion);
        }
        out.frames.push_back(frame);
    }
    const auto endpoint = [](const Target& t) {
        return rt::Loop::Endpoint{t.kind == Target::Kind::frame ? rt::Loop::End::frame : rt::Loop::End::point, t.index};
    };
    for (const Loop& l : model.loops) out.loops.push_back({l.name, endpoint(l.a), endpoint(l.b), l.expressed_in, l.components});
    out.independent = model.independent;
    for (const Point& p : model.points) {
        rt::Point point{p.name, p.frame, {}};
        for (int k = 0; k < 3; ++k) point.position[k] = number(p.at[k], parameters);
        out.points.push_back(point);
    }
    return out;
}

}  // namespace kingen::model
