// Closed-form symbolic poses for printing and for checking against the lecture: each entry expanded
// in sines and cosines of merged angles and contracted back by the addition theorems.
#pragma once

#include "kingen/model/model.hpp"

#include <cstddef>
#include <memory>
#include <optional>

namespace kingen::derive {

GiNaC::matrix closed_form_pose(const model::Model& model, int frame);            // H_world^frame, 4×4
GiNaC::matrix closed_form_pose(const model::Model& model, int from, int to);     // H_from^to, 4×4
GiNaC::matrix closed_form_position(const model::Model& model, int point);        // p_world, 3×1

// The closed forms of a tree's frames and points bounded in size: a pose is nullopt as soon as one expression on
// the way (an entry of a partial pose) has more than `max_size` nodes (GiNaC's expression tree, shared subtrees
// counted each time), so that finding out is cheap too. Decimal angles such as 1.5708 do not fold, and such closed
// forms grow several-fold per joint. Each frame's walk goes on from its parent's, so that all poses of a tree
// cost one walk of it; a frame whose parent outgrew the bound outgrows it too.
class BoundedClosedForms {
public:
    BoundedClosedForms(const model::Model& model, std::size_t max_size);
    ~BoundedClosedForms();
    BoundedClosedForms(const BoundedClosedForms&) = delete;
    BoundedClosedForms& operator=(const BoundedClosedForms&) = delete;

    std::optional<GiNaC::matrix> pose(int frame);     // H_world^frame
    std::optional<GiNaC::matrix> position(int point); // p_world

private:
    struct Tree;
    std::unique_ptr<Tree> tree_;
};

// H_from^to as closed_form_pose, or nullopt as soon as an expression on the way has more than `max_size` nodes.
std::optional<GiNaC::matrix> bounded_closed_form_pose(const model::Model& model, int from, int to, std::size_t max_size);

// The bound `kingen print` uses: just above the largest expression of every spec in specs/ (489 nodes, delta's
// H_lower2^F; 257 from world) and of the URDFs whose angles snap to multiples of pi/12 (485, panda's fingers), so
// that those print in full. Decimal angles grow far faster: xarm's links reach 65, 154, 392, then its gripper 1040
// and 2534 nodes; nao's fingers 591, 746, 1420. Printing nao takes 1.4 s (CPU) at 500, 2.5 s at 600, 5 s unbounded.
inline constexpr std::size_t print_size_bound = 500;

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
