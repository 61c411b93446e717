// What bench/ times, shared by the Google Benchmark program and the callgrind driver: the generated UR5 and Panda
// kernels, KDL chains from the makers' DH tables (tests/kernels/kdl_dh_chains.hpp), kingen's runtime,
// and the n × sincos floor, each writing its outputs to memory.
#pragma once

#include "panda.hpp"
#include "panda_simd.hpp"
#include "ur5.hpp"
#include "ur5_simd.hpp"

#include "kdl_dh_chains.hpp"

#include "kingen/model/build.hpp"
#include "kingen/model/to_runtime.hpp"

#include <kingen/rt/data.hpp>
#include <kingen/rt/forward_kinematics.hpp>
#include <kingen/rt/jacobian.hpp>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>

#include <Eigen/Core>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace kingen::bench {

constexpr double pi = EIGEN_PI;
constexpr int table_size = 1024;  // configurations, cycled through
constexpr int batch = 8;          // configurations per call of a _batch function

template <int N>
std::vector<Eigen::Matrix<double, N, 1>> configurations(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> angle(-pi, pi);
    std::vector<Eigen::Matrix<double, N, 1>> out(table_size);
    for (auto& q : out)
        for (int i = 0; i < N; ++i) q[i] = angle(rng);
    return out;
}

// One robot: its configurations in every form the contenders take, and their workspaces, allocated once.
template <int N>
struct Fixture {
    std::vector<Eigen::Matrix<double, N, 1>> q;
    std::vector<Eigen::VectorXd> qx;
    std::vector<KDL::JntArray> qk;
    KDL::Chain chain;
    KDL::ChainFkSolverPos_recursive fk;
    KDL::ChainJntToJacSolver jac;
    KDL::Frame frame;
    KDL::Jacobian kdl_jacobian;
    rt::Model model;
    rt::Data data;
    int tip;
    rt::Jacobian J;

    Fixture(const KDL::Chain& c, const std::string& spec, const std::string& tip_frame, unsigned seed)
        : q(configurations<N>(seed)), chain(c), fk(chain), jac(chain), kdl_jacobian(N),
          model(load_runtime(spec)), data(model), J(6, N) {
        for (const auto& x : q) {
            qx.emplace_back(x);
            KDL::JntArray k(N);
            k.data = x;
            qk.push_back(k);
        }
        tip = model::load(spec).frame_index(tip_frame);
    }

    static rt::Model load_runtime(const std::string& spec) {
        const model::Model m = model::load(spec);
        return model::to_runtime(m, model::parameter_values(m));
    }
};

// What the contenders write, one set per robot. Every output lands in memory and nothing is summed afterwards, so
// that a count is the contender's own work (the loops make the stores observable with benchmark::ClobberMemory).
template <int N>
struct Outputs {
    Eigen::Matrix4d H;
    Eigen::Matrix<double, 6, N> J;
    double sine[N], cosine[N];
    Eigen::Matrix4d batch_H[batch];
    Eigen::Matrix<double, 6, N> batch_J[batch];
};

// The contenders, one call each on configuration i of fixture f, writing into o.
template <int N>
void sincos_floor(Fixture<N>& f, Outputs<N>& o, int i) {
    for (int j = 0; j < N; ++j) {
        const double x = f.q[i][j];  // one argument, so that GCC fuses the pair into one sincos call
        o.sine[j] = std::sin(x);
        o.cosine[j] = std::cos(x);
    }
}

// A robot's generated kernels as contenders: scalar, generated with --simd, and the --simd batch function on the
// `batch` configurations from i on (rounded down to a multiple of `batch`).
struct Ur5 {
    static constexpr int dof = 6;
    static void pose(Fixture<6>& f, Outputs<6>& o, int i) { o.H = ur5::pose_tool0(f.q[i]); }
    static void pose_and_jacobian(Fixture<6>& f, Outputs<6>& o, int i) { ur5::pose_and_jacobian_tool0(f.q[i], o.H, o.J); }
    static void simd_pose(Fixture<6>& f, Outputs<6>& o, int i) { o.H = ur5_simd::pose_tool0(f.q[i]); }
    static void simd_pose_and_jacobian(Fixture<6>& f, Outputs<6>& o, int i) {
        ur5_simd::pose_and_jacobian_tool0(f.q[i], o.H, o.J);
    }
    static void batch_pose_and_jacobian(Fixture<6>& f, Outputs<6>& o, int i) {
        ur5_simd::pose_and_jacobian_tool0_batch(&f.q[i & ~(batch - 1)], o.batch_H, o.batch_J, batch);
    }
};

struct Panda {
    static constexpr int dof = 7;
    static void pose(Fixture<7>& f, Outputs<7>& o, int i) { o.H = panda::pose_flange(f.q[i]); }
    static void pose_and_jacobian(Fixture<7>& f, Outputs<7>& o, int i) {
        panda::pose_and_jacobian_flange(f.q[i], o.H, o.J);
    }
    static void simd_pose(Fixture<7>& f, Outputs<7>& o, int i) { o.H = panda_simd::pose_flange(f.q[i]); }
    static void simd_pose_and_jacobian(Fixture<7>& f, Outputs<7>& o, int i) {
        panda_simd::pose_and_jacobian_flange(f.q[i], o.H, o.J);
    }
    static void batch_pose_and_jacobian(Fixture<7>& f, Outputs<7>& o, int i) {
        panda_simd::pose_and_jacobian_flange_batch(&f.q[i & ~(batch - 1)], o.batch_H, o.batch_J, batch);
    }
};

template <int N>
void kdl_pose(Fixture<N>& f, Outputs<N>&, int i) { f.fk.JntToCart(f.qk[i], f.frame); }

template <int N>
void kdl_jacobian(Fixture<N>& f, Outputs<N>&, int i) { f.jac.JntToJac(f.qk[i], f.kdl_jacobian); }

template <int N>
void runtime_pose(Fixture<N>& f, Outputs<N>&, int i) { rt::forward_kinematics(f.model, f.data, f.qx[i]); }

template <int N>
void runtime_pose_and_jacobian(Fixture<N>& f, Outputs<N>&, int i) {
    rt::frame_jacobian(f.model, f.data, f.qx[i], f.tip, f.J);  // forward kinematics first, into data
}

// Every contender for one robot, in report order: add(name, contender, configurations per call).
template <class Robot, class Add>
void for_each_contender(Add&& add) {
    add("floor", [](auto& f, auto& o, int i) { sincos_floor(f, o, i); }, 1);
    add("pose", [](auto& f, auto& o, int i) { Robot::pose(f, o, i); }, 1);
    add("pose_and_jacobian", [](auto& f, auto& o, int i) { Robot::pose_and_jacobian(f, o, i); }, 1);
    add("simd_pose", [](auto& f, auto& o, int i) { Robot::simd_pose(f, o, i); }, 1);
    add("simd_pose_and_jacobian", [](auto& f, auto& o, int i) { Robot::simd_pose_and_jacobian(f, o, i); }, 1);
    add("batch_pose_and_jacobian", [](auto& f, auto& o, int i) { Robot::batch_pose_and_jacobian(f, o, i); }, batch);
    add("kdl_pose", [](auto& f, auto& o, int i) { kdl_pose(f, o, i); }, 1);
    add("kdl_jacobian", [](auto& f, auto& o, int i) { kdl_jacobian(f, o, i); }, 1);
    add("runtime_pose", [](auto& f, auto& o, int i) { runtime_pose(f, o, i); }, 1);
    add("runtime_jacobian", [](auto& f, auto& o, int i) { runtime_pose_and_jacobian(f, o, i); }, 1);
}

}  // namespace kingen::bench
