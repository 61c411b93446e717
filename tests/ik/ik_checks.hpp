// The checks of a closed-form IK kernel against its chain's pose kernel, templates on a robot's traits (ik_traits.hpp):
// random configurations, near-singular and singular families, targets out of reach. Figures go out through WARN.
#pragma once

#include "ik_traits.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Core>
#include <Eigen/SVD>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace kingen::ik_test {

constexpr int random_configurations = 10000;
constexpr int family_configurations = 1000;  // per family, and out of reach

constexpr double contains_tolerance = 1e-9;       // q among the solutions (where the pose fixes q to that)
constexpr double pose_resolution = 1e-15;         // how well double fixes a pose's entries: q to this / sigma_min
constexpr double reproduces_tolerance = 1e-10;    // pose of every solution (and of the exactly singular ones)
constexpr double near_singular_tolerance = 1e-8;  // pose of every solution near a singularity

// What the kernel wrote into arrays for N solutions, filled beforehand with a finite sentinel and every flag set, so
// that a write beyond the returned count, or a flag left unwritten, shows.
template <class Robot, std::size_t N>
struct Solve {
    static constexpr double sentinel = 12345.678;
    std::array<Q<Robot>, N> q;
    std::array<typename Robot::Flags, N> flags;
    int n;

    Solve(const Eigen::Matrix4d& H, const Free<Robot>& free) {
        q.fill(Q<Robot>::Constant(sentinel));
        typename Robot::Flags set;
        set.singular = true;
        flags.fill(set);
        n = Robot::ik(H, free, q, flags);
    }

    bool all_finite() const {
        return std::all_of(q.begin(), q.end(), [](const Q<Robot>& x) { return x.allFinite(); });
    }
};

// The first `count` solutions of a and b are the same bits, flags included.
template <class Robot, std::size_t A, std::size_t B>
bool identical(const Solve<Robot, A>& a, const Solve<Robot, B>& b, int count) {
    for (int i = 0; i < count; ++i)
        if (std::memcmp(a.q[i].data(), b.q[i].data(), sizeof(double) * Robot::dof) != 0 ||
            a.flags[i].singular != b.flags[i].singular)
            return false;
    return true;
}

enum class Angles { plain, modulo_2pi };

// The largest joint difference; revolute joints modulo 2*pi when asked.
template <class Robot>
double distance(const Q<Robot>& a, const Q<Robot>& b, Angles angles) {
    double d = 0;
    for (int j = 0; j < Robot::dof; ++j) {
        const double e = angles == Angles::modulo_2pi && Robot::joints[j] == Joint::revolute
                             ? std::remainder(a[j] - b[j], 2 * pi)
                             : a[j] - b[j];
        d = std::max(d, std::abs(e));
    }
    return d;
}

// The distance from q to the nearest of s's solutions (infinite without one).
template <class Robot, std::size_t N>
double nearest(const Solve<Robot, N>& s, const Q<Robot>& q, Angles angles) {
    double d = std::numeric_limits<double>::infinity();
    for (int i = 0; i < s.n; ++i) d = std::min(d, distance<Robot>(s.q[i], q, angles));
    return d;
}

template <int Dof>
bool within(const Eigen::Matrix<double, Dof, 1>& q, const rt::JointLimits<Dof>& limits) {
    return (q.array() >= limits.lower.array()).all() && (q.array() <= limits.upper.array()).all();
}

// What the contract fixes beyond the pose: off-path joints 0, free joints as given.
template <class Robot>
bool fixed_joints_kept(const Q<Robot>& solution, const Free<Robot>& free) {
    for (int j = 0; j < Robot::dof; ++j)
        if (Robot::joints[j] == Joint::off_path && solution[j] != 0) return false;
    for (std::size_t k = 0; k < Robot::free_joints.size(); ++k) {
        Q<Robot> given = solution;
        given[Robot::free_joints[k]] = free[k];
        if (distance<Robot>(solution, given, Angles::modulo_2pi) > 0) return false;
    }
    return true;
}

template <int Dof>
std::string show(const Eigen::Matrix<double, Dof, 1>& q) {
    std::ostringstream out;
    out.precision(17);
    out << q.transpose();
    return out.str();
}

// The smallest singular value of the Jacobian of the joints the kernel solves (the free joints' columns left out), in
// the rows of the entries it reads: how well the pose fixes q.
template <class Robot>
double smallest_singular_value(const Q<Robot>& q) {
    Eigen::Matrix4d H;
    Eigen::Matrix<double, 6, Robot::dof> J;
    Robot::pose_and_jacobian(q, H, J);
    std::vector<int> solved;
    for (int j = 0; j < Robot::dof; ++j)
        if (Robot::joints[j] != Joint::off_path &&
            std::find(Robot::free_joints.begin(), Robot::free_joints.end(), j) == Robot::free_joints.end())
            solved.push_back(j);
    const int rows = Robot::target == Target::position ? 3 : Robot::target == Target::orientation ? 3 : 6;
    const int first = Robot::target == Target::orientation ? 3 : 0;
    Eigen::MatrixXd A(rows, solved.size());
    for (std::size_t k = 0; k < solved.size(); ++k) A.col(k) = J.col(solved[k]).segment(first, rows);
    return Eigen::JacobiSVD<Eigen::MatrixXd>(A).singularValues().minCoeff();
}

// At random configurations q within the limits: the kernel finds q (each branch's solutions modulo 2*pi, all of them
// q itself; to contains_tolerance, or to pose_resolution / sigma_min where the Jacobian's smallest singular value
// sigma_min says the pose fixes q no better, a count printed), every solution reproduces pose(q), lies within the
// limits and is unflagged, none comes twice, nothing written is NaN or inf, n <= N, fewer places give a prefix of the
// solutions, and a second call the same bits.
template <class Robot>
void check_random_configurations(unsigned seed) {
    constexpr std::size_t all_n = Robot::max_solutions, branch_n = Robot::branches;
    std::mt19937 engine(seed);
    const auto limits = Robot::limits();
    double worst_pose = 0, worst_branch_distance = 0, worst_distance = 0;
    long solutions = 0, branch_solutions = 0;
    int ill_conditioned = 0;
    for (int trial = 0; trial < random_configurations; ++trial) {
        const Q<Robot> q = random_configuration<Robot>(engine);
        const Eigen::Matrix4d H = Robot::pose(q);
        const Free<Robot> free = free_values<Robot>(q);
        INFO(Robot::name << ", configuration " << trial << ": q = " << show(q));
        const Solve<Robot, all_n> all(H, free), again(H, free);
        const Solve<Robot, branch_n> branches(H, free);
        const Solve<Robot, 1> one(H, free);
        REQUIRE(all.n >= 1);
        REQUIRE(all.n <= static_cast<int>(all_n));
        REQUIRE(branches.n == std::min(all.n, static_cast<int>(branch_n)));
        REQUIRE(one.n == std::min(all.n, 1));
        REQUIRE(all.all_finite());
        REQUIRE(branches.all_finite());
        REQUIRE(one.all_finite());
        REQUIRE(again.n == all.n);
        REQUIRE(identical(all, again, all.n));
        REQUIRE(identical(branches, all, branches.n));
        REQUIRE(identical(one, all, one.n));
        for (int i = 0; i < all.n; ++i) {
            INFO("solution " << i << ": " << show(all.q[i]));
            const double e = pose_error<Robot>(Robot::pose(all.q[i]), H);
            worst_pose = std::max(worst_pose, e);
            REQUIRE(e <= reproduces_tolerance);
            REQUIRE(within(all.q[i], limits));
            REQUIRE_FALSE(all.flags[i].singular);
            REQUIRE(fixed_joints_kept<Robot>(all.q[i], free));
            for (int k = 0; k < i; ++k) REQUIRE(distance<Robot>(all.q[i], all.q[k], Angles::plain) > contains_tolerance);
        }
        const double branch_distance = nearest(branches, q, Angles::modulo_2pi), d = nearest(all, q, Angles::plain);
        worst_branch_distance = std::max(worst_branch_distance, branch_distance);
        worst_distance = std::max(worst_distance, d);
        const double sigma_min = smallest_singular_value<Robot>(q);
        const double tolerance = std::max(contains_tolerance, pose_resolution / sigma_min);
        ill_conditioned += tolerance > contains_tolerance;
        INFO("smallest singular value of the Jacobian " << sigma_min << ": q asked to " << tolerance);
        REQUIRE(branch_distance <= tolerance);
        REQUIRE(d <= tolerance);
        solutions += all.n;
        branch_solutions += branches.n;
    }
    WARN(Robot::name << ", " << random_configurations << " random configurations: mean "
                     << double(solutions) / random_configurations << " solutions (" << all_n << " places), "
                     << double(branch_solutions) / random_configurations << " of " << branch_n
                     << " branches; worst pose error " << worst_pose << "; q found to " << worst_distance
                     << " (its branch modulo 2 pi to " << worst_branch_distance << "); " << ill_conditioned
                     << " configurations fix q only to worse than " << contains_tolerance
                     << " (asked to pose_resolution / sigma_min)");
}

// What a family of configurations asks of the flags: nothing, a flagged solution at every configuration, or one at
// as many as can be (then a configuration may get no solution at all).
enum class Flagged { any, always, counted };

// One family of (near-)singular configurations: solutions exist (unless `counted`), are finite and within the limits,
// and reproduce the pose to `tolerance`; `always`, at least one of them is flagged singular. Returns at how many
// configurations one was.
template <class Robot>
int check_family(const Family<Robot::dof>& family, unsigned seed, double tolerance, Flagged flagged) {
    constexpr std::size_t all_n = Robot::max_solutions;
    std::mt19937 engine(seed);
    const auto limits = Robot::limits();
    double worst_pose = 0, worst_distance = 0;
    long solutions = 0, flags = 0;
    int flagged_configurations = 0;
    for (int trial = 0; trial < family_configurations; ++trial) {
        Q<Robot> q = random_configuration<Robot>(engine);
        family.set(q);
        INFO(Robot::name << ", " << family.name << ", configuration " << trial << ": q = " << show(q));
        REQUIRE(within(q, limits));  // the family is the traits' to keep within the limits
        const Eigen::Matrix4d H = Robot::pose(q);
        const Solve<Robot, all_n> s(H, free_values<Robot>(q));
        if (flagged != Flagged::counted) REQUIRE(s.n >= 1);
        REQUIRE(s.n <= static_cast<int>(all_n));
        REQUIRE(s.all_finite());
        bool any_flagged = false;
        for (int i = 0; i < s.n; ++i) {
            INFO("solution " << i << ": " << show(s.q[i]));
            const double e = pose_error<Robot>(Robot::pose(s.q[i]), H);
            worst_pose = std::max(worst_pose, e);
            REQUIRE(e <= tolerance);
            REQUIRE(within(s.q[i], limits));
            any_flagged = any_flagged || s.flags[i].singular;
            flags += s.flags[i].singular;
        }
        if (flagged == Flagged::always) REQUIRE(any_flagged);
        flagged_configurations += any_flagged;
        if (s.n > 0) worst_distance = std::max(worst_distance, nearest(s, q, Angles::modulo_2pi));
        solutions += s.n;
    }
    WARN(Robot::name << ", " << family.name << ": mean " << double(solutions) / family_configurations
                     << " solutions, " << flags << " flagged singular (at " << flagged_configurations << " of "
                     << family_configurations << " configurations); worst pose error " << worst_pose
                     << "; q found to " << worst_distance << " modulo 2 pi");
    return flagged_configurations;
}

template <class Robot>
void check_near_singular(unsigned seed) {
    const std::vector<Family<Robot::dof>> families = Robot::near_singular();
    if (families.empty()) WARN(Robot::name << ": no near-singular families");
    for (const auto& family : families) check_family<Robot>(family, seed, near_singular_tolerance, Flagged::any);
}

template <class Robot>
void check_singular(unsigned seed) {
    const std::vector<Family<Robot::dof>> families = Robot::singular();
    if (families.empty()) WARN(Robot::name << ": no exactly singular families");
    for (const auto& family : families) check_family<Robot>(family, seed, reproduces_tolerance, Flagged::always);
}

// The exactly singular families whose flagged solution the kernel can miss (PartlyFlagged): everything check_singular
// asks of each solution, and a flagged one at no fewer than the floor's share of the configurations.
template <class Robot>
void check_partly_flagged(unsigned seed) {
    const std::vector<PartlyFlagged<Robot::dof>> families = Robot::partly_flagged();
    if (families.empty()) WARN(Robot::name << ": no partly flagged families");
    for (const auto& f : families) {
        const double share =
            double(check_family<Robot>(f.family, seed, reproduces_tolerance, Flagged::counted)) / family_configurations;
        INFO(Robot::name << ", " << f.family.name << ": flagged at " << share << " of the configurations");
        REQUIRE(share >= f.floor);
    }
}

// Poses of random configurations with the position moved out along its direction to ten times the farthest position
// among them (from the origin to (1, 0, 0) for a frame that never leaves it): no solution, and nothing written is
// NaN or inf.
template <class Robot>
void check_out_of_reach(unsigned seed) {
    if (Robot::target == Target::orientation) {
        WARN(Robot::name << ": the kernel reads no position to move out of reach");
        return;
    }
    std::mt19937 engine(seed);
    std::vector<Q<Robot>> qs;
    double reach = 0;
    for (int trial = 0; trial < family_configurations; ++trial) {
        qs.push_back(random_configuration<Robot>(engine));
        reach = std::max(reach, Robot::pose(qs.back()).template topRightCorner<3, 1>().norm());
    }
    int moved = 0;
    for (const Q<Robot>& q : qs) {
        Eigen::Matrix4d H = Robot::pose(q);
        const double r = H.topRightCorner<3, 1>().norm();
        if (reach > 0 && r < 1e-3 * reach) continue;  // no direction to move along
        // A frame that never leaves the origin (an orientation chain) has every other position out of reach.
        if (reach == 0) H.topRightCorner<3, 1>() = Eigen::Vector3d(1, 0, 0);
        else H.topRightCorner<3, 1>() *= 10 * reach / r;
        INFO(Robot::name << ", position of q = " << show(q) << " moved to " << show<3>(H.topRightCorner<3, 1>()));
        const Solve<Robot, Robot::max_solutions> s(H, free_values<Robot>(q));
        REQUIRE(s.n == 0);
        REQUIRE(s.all_finite());
        ++moved;
    }
    REQUIRE(moved > 0);
    if (reach == 0) WARN(Robot::name << ": " << moved << " poses moved from the origin to (1, 0, 0): none solved");
    else WARN(Robot::name << ": " << moved << " poses moved to " << 10 * reach << " (10 times the farthest of "
                          << family_configurations << " random configurations): none solved");
}

}  // namespace kingen::ik_test
