// Closed-form symbolic poses for printing and for checking against the lecture: each entry expanded
// in sines and cosines of merged angles and contracted back by the addition theorems.
#pragma once

#include "kingen/model/model.hpp"

namespace kingen::derive {

GiNaC::matrix closed_form_pose(const model::Model& model, int frame);            // H_world^frame, 4×4
GiNaC::matrix closed_form_pose(const model::Model& model, int from, int to);     // H_from^to, 4×4
GiNaC::matrix closed_form_position(const model::Model& model, int point);        // p_world, 3×1

// The geometric Jacobian [J_v; J_w] (6 × dof) of a frame origin or point, in world coordinates or,
// with `in_own_frame`, in the coordinates of the target's frame.
GiNaC::matrix closed_form_jacobian(const model::Model& model, const model::Target& target, bool in_own_frame);

// The determinant that decides singularity: of J when it is square, else of the rows of J_v (or of J) that are
// not identically zero when they form a square block (a planar arm's J_v). Throws kingen::Error otherwise.
GiNaC::ex closed_form_determinant(const GiNaC::matrix& jacobian, const std::vector<GiNaC::symbol>& joints);

// Φ (m × 1) of every loop and Φ_q (m × dof) in closed form.
GiNaC::matrix closed_form_constraints(const model::Model& model);
GiNaC::matrix closed_form_constraint_jacobian(const model::Model& model, const GiNaC::matrix& phi);

// The homogeneous inverse (2.30): [R^T, −R^T d; 0, 1], entries simplified as above.
GiNaC::matrix inverse_pose(const GiNaC::matrix& H, const std::vector<GiNaC::symbol>& joints);

}  // namespace kingen::derive
