// Closed-form symbolic poses for printing and for checking against the lecture: each entry expanded
// in sines and cosines of merged angles and contracted back by the addition theorems.
#pragma once

#include "kingen/model/model.hpp"

namespace kingen::derive {

GiNaC::matrix closed_form_pose(const model::Model& model, int frame);            // H_world^frame, 4×4
GiNaC::matrix closed_form_pose(const model::Model& model, int from, int to);     // H_from^to, 4×4
GiNaC::matrix closed_form_position(const model::Model& model, int point);        // p_world, 3×1

// The homogeneous inverse (2.30): [R^T, −R^T d; 0, 1], entries simplified as above.
GiNaC::matrix inverse_pose(const GiNaC::matrix& H, const std::vector<GiNaC::symbol>& joints);

}  // namespace kingen::derive
