// The report's content for a chain: drawings, facts, poses, Jacobians with det J and the singular set, loop
// constraints, Euler/RPY inversions and the kernels' operation counts.
#pragma once

#include "kingen/model/model.hpp"
#include "kingen/report/report.hpp"
#include "kingen/spec/ast.hpp"

namespace kingen::report {

// The views the report draws the chain in, at q = 0.
inline constexpr std::array<draw::View, 4> report_views = {draw::View::iso, draw::View::front, draw::View::side, draw::View::top};

// `spec` is what `model` was built from (its DH tables are shown as written).
Report build_report(const spec::Spec& spec, const model::Model& model);

}  // namespace kingen::report
