#include "kingen/derive/chain_walker.hpp"

namespace kingen::derive {
namespace {

bool same(const Vec3& a, const Vec3& b) {
    return a[0].is_equal(b[0]) && a[1].is_equal(b[1]) && a[2].is_equal(b[2]);
}

}  // namespace

ChainWalker::ChainWalker(Sink& sink) : sink_(sink) {
    for (int i = 0; i < 3; ++i) {
        p_[i] = 0;
        for (int j = 0; j < 3; ++j) base_[i][j] = i == j ? 1 : 0;
    }
}

void ChainWalker::apply(const model::Motion& m) {
    if (m.amount.is_zero()) return;
    if (m.kind == model::Motion::Kind::rotation) rotate(m.axis, m.amount);
    else translate(m.axis, m.amount);
}

void ChainWalker::apply_all(const std::vector<model::Motion>& motions) {
    for (const model::Motion& m : motions) apply(m);
}

void ChainWalker::rotate(const Vec3& axis, const GiNaC::ex& angle) {
    if (run_axis_ && same(*run_axis_, axis)) {
        run_angle_ = (run_angle_ + angle).expand();
    } else {
        if (run_axis_) base_ = pose().R;
        run_axis_ = axis;
        run_angle_ = angle;
    }
    columns_ = {};
}

void ChainWalker::translate(const Vec3& axis, const GiNaC::ex& distance) {
    Vec3 step{0, 0, 0};
    for (int k = 0; k < 3; ++k) {
        if (axis[k].is_zero()) continue;
        const Vec3 column = this->axis(k);
        for (int i = 0; i < 3; ++i) step[i] += axis[k] * distance * column[i];
    }
    for (int i = 0; i < 3; ++i) p_[i] = sink_.bind(p_[i] + step[i]);
}

Vec3 ChainWalker::axis(int k) {
    if (!run_axis_) return {base_[0][k], base_[1][k], base_[2][k]};
    if (columns_[k]) return *columns_[k];
    // Column k of the run's rotation (Rodrigues): c·e_k + s·(u × e_k) + (1 − c)·u_k·u; exact zeros fold away.
    const auto [c, s] = sink_.cos_sin(run_angle_);
    const Vec3& u = *run_axis_;
    Vec3 e{0, 0, 0};
    e[k] = 1;
    const Vec3 cross{u[1] * e[2] - u[2] * e[1], u[2] * e[0] - u[0] * e[2], u[0] * e[1] - u[1] * e[0]};
    Vec3 r;
    for (int i = 0; i < 3; ++i) r[i] = (c * e[i] + s * cross[i] + (1 - c) * u[k] * u[i]).expand();
    Vec3 column;
    for (int i = 0; i < 3; ++i)
        column[i] = sink_.bind(base_[i][0] * r[0] + base_[i][1] * r[1] + base_[i][2] * r[2]);
    columns_[k] = column;
    return column;
}

Pose ChainWalker::pose() {
    Pose out;
    for (int k = 0; k < 3; ++k) {
        const Vec3 column = axis(k);
        for (int i = 0; i < 3; ++i) out.R[i][k] = column[i];
    }
    out.p = p_;
    return out;
}

}  // namespace kingen::derive
