#include "kingen/derive/chain_walker.hpp"

namespace kingen::derive {
namespace {

bool same(const Vec3& a, const Vec3& b) {
    return a[0].is_equal(b[0]) && a[1].is_equal(b[1]) && a[2].is_equal(b[2]);
}

}  // namespace

Pose Pose::identity() {
    Pose out;
    for (int i = 0; i < 3; ++i) {
        out.p[i] = 0;
        for (int j = 0; j < 3; ++j) out.R[i][j] = i == j ? 1 : 0;
    }
    return out;
}

ChainWalker::ChainWalker(Sink& sink, std::vector<GiNaC::symbol> joints, const Pose& start)
    : sink_(sink), joints_(std::move(joints)), base_(start.R), p_(start.p) {}

void ChainWalker::apply(const model::Motion& m) {
    if (m.amount.is_zero()) return;
    if (m.kind == model::Motion::Kind::rotation) rotate(m);
    else translate(m);
}

void ChainWalker::apply_all(const std::vector<model::Motion>& motions) {
    for (const model::Motion& m : motions) apply(m);
}

std::vector<std::pair<int, GiNaC::ex>> ChainWalker::rates(const GiNaC::ex& amount) const {
    std::vector<std::pair<int, GiNaC::ex>> out;
    const GiNaC::ex e = amount.expand();
    for (const int i : joints_.in(e))
        if (const GiNaC::ex k = e.coeff(joints_.symbol(i), 1); !k.is_zero()) out.emplace_back(i, k);
    return out;
}

Vec3 ChainWalker::in_world(const Vec3& local) {
    Vec3 sum{0, 0, 0};
    for (int k = 0; k < 3; ++k) {
        if (local[k].is_zero()) continue;
        const Vec3 column = axis(k);
        for (int i = 0; i < 3; ++i) sum[i] += local[k] * column[i];
    }
    for (int i = 0; i < 3; ++i) sum[i] = sink_.bind(sum[i]);
    return sum;
}

void ChainWalker::rotate(const model::Motion& m) {
    if (run_axis_ && same(*run_axis_, m.axis)) {
        run_angle_ = (run_angle_ + m.amount).expand();
    } else {
        if (run_axis_) base_ = pose().R;
        run_axis_ = m.axis;
        run_angle_ = m.amount;
    }
    columns_ = {};
    auto r = rates(m.amount);
    if (r.empty()) return;
    // The run turns about m.axis, which it leaves fixed: the world axis is base_ · axis.
    Vec3 world{0, 0, 0};
    for (int i = 0; i < 3; ++i) {
        for (int k = 0; k < 3; ++k) world[i] += base_[i][k] * m.axis[k];
        world[i] = sink_.bind(world[i]);
    }
    events_.push_back({m.kind, world, m.amount, {0, 0, 0}, std::move(r)});
}

void ChainWalker::translate(const model::Motion& m) {
    const Vec3 direction = in_world(m.axis);
    Vec3 increment;
    for (int i = 0; i < 3; ++i) {
        increment[i] = sink_.bind(m.amount * direction[i]);
        p_[i] = sink_.bind(p_[i] + increment[i]);
    }
    events_.push_back({m.kind, direction, m.amount, increment, rates(m.amount)});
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
