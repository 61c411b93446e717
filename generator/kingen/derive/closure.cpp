#include "kingen/derive/closure.hpp"

#include "kingen/derive/chain_walker.hpp"
#include "kingen/derive/kernels.hpp"

namespace kingen::derive {
namespace {

Pose walk(Sink& sink, const model::Model& model, const model::Target& t) {
    ChainWalker walker(sink, joint_symbols(model));
    walker.apply_all(motions_to(model, t));
    return walker.pose();
}

}  // namespace

std::vector<GiNaC::ex> closure(Sink& sink, const model::Model& model, const model::Loop& loop) {
    const Pose a = walk(sink, model, loop.a);
    const Pose b = walk(sink, model, loop.b);
    const Mat3 in = loop.expressed_in == 0 ? walk(sink, model, {model::Target::Kind::frame, 0}).R
                                           : walk(sink, model, {model::Target::Kind::frame, loop.expressed_in}).R;
    // R_b^T R_a, needed only for orientation rows.
    const auto relative = [&](int i, int j) {
        GiNaC::ex sum = 0;
        for (int k = 0; k < 3; ++k) sum += b.R[k][i] * a.R[k][j];
        return sink.bind(sum);
    };
    std::vector<GiNaC::ex> rows;
    GiNaC::ex scale;  // 1 / (2 sqrt(1 + trace)), shared by the orientation rows
    for (int c : loop.components) {
        if (c < 3) {
            GiNaC::ex row = 0;
            for (int k = 0; k < 3; ++k) row += in[k][c] * (a.p[k] - b.p[k]);
            rows.push_back(sink.bind(row));
            continue;
        }
        if (scale.is_zero()) scale = sink.bind(1 / (2 * GiNaC::sqrt(1 + relative(0, 0) + relative(1, 1) + relative(2, 2))));
        const int i = (c - 3 + 2) % 3, j = (c - 3 + 1) % 3;  // rx: (2,1) − (1,2), ry: (0,2) − (2,0), rz: (1,0) − (0,1)
        rows.push_back(sink.bind(scale * (relative(i, j) - relative(j, i))));
    }
    return rows;
}

std::vector<GiNaC::ex> closures(Sink& sink, const model::Model& model) {
    std::vector<GiNaC::ex> out;
    for (const model::Loop& l : model.loops)
        for (const GiNaC::ex& row : closure(sink, model, l)) out.push_back(row);
    return out;
}

}  // namespace kingen::derive
