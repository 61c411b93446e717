// The report's tables of what the chain is made of: joints, mimic joints, parameters, DH tables as the spec writes
// them, frames with their transforms, points and loops.
#pragma once

#include "kingen/model/model.hpp"
#include "kingen/report/report.hpp"
#include "kingen/spec/ast.hpp"

#include <vector>

namespace kingen::report {

Table joints_table(const model::Model& model);
Table mimic_table(const model::Model& model);
Table parameters_table(const model::Model& model);
// One paragraph (convention and parent) and one table of rows per DH table of the spec; none without.
std::vector<Block> dh_tables(const spec::Spec& spec);
Table frames_table(const model::Model& model);  // each frame's transform from its parent as elementary motions
Table points_table(const model::Model& model);
Table loops_table(const model::Model& model);

// A motion as the spec's factors write it: Rz(q1), Tx(0.425), Rot(ax, ay, az, a), Tu(ax, ay, az, d).
std::string motion_text(const model::Motion& motion);

}  // namespace kingen::report
