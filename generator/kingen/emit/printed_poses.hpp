// The poses `kingen print` and `kingen report` show: H_G^F of the chosen frames in closed form, then (from world)
// every point's position. A pose whose closed form exceeds derive::print_size_bound is shown as its parent's pose
// times its own transform, H_G^F = H_G^P · H_P^F with H_P^F in closed form, so that the output grows linearly along
// the chain instead of expanding full products.
#pragma once

#include "kingen/emit/matrix_format.hpp"
#include "kingen/model/model.hpp"

#include <ginac/ginac.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace kingen::emit {

// A symbol with a lower and an upper index: H_world^tool0, p_world^hook.
struct Title {
    std::string symbol, lower, upper;
};

struct PrintedPose {
    Title title;  // of `matrix`
    GiNaC::matrix matrix;
    // For a pose too large to show in closed form: {pose, first, second} with pose = first · second, and `matrix` the
    // closed form of the second.
    std::optional<std::array<Title, 3>> product;
};

// H_world^tool0 (text), H_{\mathrm{world}}^{\mathrm{tool\_0}} (LaTeX), <msubsup><mi>H</mi><mtext>world</mtext>... (MathML).
std::string written(const Title& title, Format format);

// Why a pose is shown as a product: "its closed form exceeds 500 expression nodes".
std::string product_reason();

// `frames` (indices, world excluded) from frame `from`; every point too when `points` (from world only).
std::vector<PrintedPose> printed_poses(const model::Model& model, int from, const std::vector<int>& frames, bool points);

}  // namespace kingen::emit
