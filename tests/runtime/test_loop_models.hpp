// Closed-loop mechanisms built by hand as rt::Models, the way the front end fills Model::loops from a spec's
// `loops:` (the same mechanisms as specs/four_bar.yaml, five_bar.yaml, delta.yaml and the lecture's
// parallelogram), plus loops of every kind on the tree test models.
#pragma once

#include "kingen/rt/model.hpp"

#include "test_models.hpp"
#include "test_support.hpp"  // pi

#include <Eigen/Core>

#include <cmath>
#include <string>
#include <vector>

namespace kingen::rt::test {

inline Loop::Endpoint frame_end(int index) { return {Loop::End::frame, index}; }
inline Loop::Endpoint point_end(int index) { return {Loop::End::point, index}; }

// Aufgabe 2.5, the parallelogram arm: G1 = Rz(phi1) Tx(l1), G2 = Rz(phi2) Tx(l2), G3 = Rz(phi3) Tx(l1),
// G4 = Rz(phi4) Tx(l2) chained, closed by p_G4 = 0 in x and y. q = (phi1, phi2, phi3, phi4).
struct Parallelogram {
    double l1 = 1.2, l2 = 0.7;

    Model model() const {
        const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), z = Eigen::Vector3d::UnitZ();
        Model m;
        m.joint_names = {"phi1", "phi2", "phi3", "phi4"};
        m.frames = {{"world", -1, {}},
                    {"G1", 0, {rotation(z, joint(0)), translation(x, constant(l1))}},
                    {"G2", 1, {rotation(z, joint(1)), translation(x, constant(l2))}},
                    {"G3", 2, {rotation(z, joint(2)), translation(x, constant(l1))}},
                    {"G4", 3, {rotation(z, joint(3)), translation(x, constant(l2))}}};
        m.loops = {{"closure", frame_end(4), frame_end(0), 0, {0, 1}}};
        m.independent = {0, 2};
        return m;
    }
};

// specs/four_bar.yaml (Drake's four_bar.sdf): links A, B, C about y; A at the world origin, B at A's
// (a, 0.1, 0), C at the world's (-g, 0.2, 0); B's and C's far ends (b, 0, 0) and (c, 0, 0) meet in x and z.
// q = (q_WA, q_AB, q_WC); q_WA is independent.
struct FourBar {
    double a = 4, b = 4, c = 4, g = 2;

    Model model() const {
        const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
        Model m;
        m.joint_names = {"q_WA", "q_AB", "q_WC"};
        m.frames = {{"world", -1, {}},
                    {"A", 0, {rotation(y, joint(0))}},
                    {"B", 1, {translation(x, constant(a)), translation(y, constant(0.1)), rotation(y, joint(1))}},
                    {"C", 0, {translation(x, constant(-g)), translation(y, constant(0.2)), rotation(y, joint(2))}}};
        m.points = {{"B_end", 2, {b, 0, 0}}, {"C_end", 3, {c, 0, 0}}};
        m.loops = {{"closure", point_end(0), point_end(1), 0, {0, 2}}};
        m.independent = {0};
        return m;
    }
};

// specs/five_bar.yaml: base joints q1, q2 at (-d, 0) and (d, 0) about z, proximal links l1, elbows q3, q4,
// distal links l2 meeting at the end effector (tip_left) in x and y. q = (q1, q2, q3, q4); q1, q2 independent.
struct FiveBar {
    double d = 0.1, l1 = 0.25, l2 = 0.3;

    Model model() const {
        const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), z = Eigen::Vector3d::UnitZ();
        Model m;
        m.joint_names = {"q1", "q2", "q3", "q4"};
        m.frames = {{"world", -1, {}},
                    {"left_proximal", 0, {translation(x, constant(-d)), rotation(z, joint(0))}},
                    {"left_distal", 1, {translation(x, constant(l1)), rotation(z, joint(2))}},
                    {"right_proximal", 0, {translation(x, constant(d)), rotation(z, joint(1))}},
                    {"right_distal", 3, {translation(x, constant(l1)), rotation(z, joint(3))}}};
        m.points = {{"tip_left", 2, {l2, 0, 0}}, {"tip_right", 4, {l2, 0, 0}}};
        m.loops = {{"closure", point_end(0), point_end(1), 0, {0, 1}}};
        m.independent = {0, 1};
        return m;
    }
};

// specs/delta.yaml: three legs at base angles 0, 120, 240 degrees. Leg i: upper arm turned by the actuated
// theta_i about the tangential axis y at radius R, length L; at the elbow a universal joint Ry(beta_i)
// Rz(gamma_i) and the lower arm, length l, along x (two joints: the arm cannot spin about itself). Leg 1
// carries the platform through a spherical wrist Ry(s1) Rx(s2) Rz(s3) (singular only when the platform's z
// axis lies along the lower arm's y axis, far from the workspace), with the platform's centre r further
// along the platform's -x. Loops: the platform stays parallel to the base (rx, ry, rz to the world), and
// the ends of lower arms 2 and 3 meet the platform's attachment points in x, y, z. 12 joints, 9 rows,
// mobility 3. q = (theta1, theta2, theta3, beta1, gamma1, beta2, gamma2, beta3, gamma3, s1, s2, s3).
struct Delta {
    double R = 0.2, r = 0.05, L = 0.3, l = 0.5;

    static constexpr double leg_angle(int leg) { return leg * 2.0 * pi / 3.0; }

    Model model() const {
        const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
        Model m;
        m.joint_names = {"theta1", "theta2", "theta3", "beta1", "gamma1", "beta2",
                         "gamma2", "beta3",  "gamma3", "s1",    "s2",     "s3"};
        m.frames = {{"world", -1, {}}};
        for (int leg = 0; leg < 3; ++leg) {
            const int upper = static_cast<int>(m.frames.size());
            m.frames.push_back({"upper" + std::to_string(leg + 1), 0,
                                {rotation(z, constant(leg_angle(leg))), translation(x, constant(R)),
                                 rotation(y, joint(leg))}});
            m.frames.push_back({"lower" + std::to_string(leg + 1), upper,
                                {translation(x, constant(L)), rotation(y, joint(3 + 2 * leg)),
                                 rotation(z, joint(4 + 2 * leg))}});
        }
        const int lower1 = 2;
        m.frames.push_back({"wrist", lower1,
                            {translation(x, constant(l)), rotation(y, joint(9)), rotation(x, joint(10)),
                             rotation(z, joint(11))}});
        m.frames.push_back({"platform", 7, {translation(x, constant(-r))}});
        const int platform = 8;
        m.points = {{"wrist2", 4, {l, 0, 0}},
                    {"wrist3", 6, {l, 0, 0}},
                    {"attach2", platform, {r * std::cos(leg_angle(1)), r * std::sin(leg_angle(1)), 0}},
                    {"attach3", platform, {r * std::cos(leg_angle(2)), r * std::sin(leg_angle(2)), 0}},
                    {"tcp", platform, {0, 0, -0.02}}};
        m.loops = {{"level", frame_end(platform), frame_end(0), 0, {3, 4, 5}},
                   {"leg2", point_end(0), point_end(2), 0, {0, 1, 2}},
                   {"leg3", point_end(1), point_end(3), 0, {0, 1, 2}}};
        m.independent = {0, 1, 2};
        return m;
    }

    // The symmetric pose with every theta_i = theta, assembled in closed form: in each leg's vertical
    // plane the lower arm runs from the elbow (R + L cos theta, -L sin theta) to the attachment point
    // (r, -depth) with gamma = 0, so theta + beta is its angle below the horizontal; the wrist undoes it.
    Eigen::VectorXd symmetric_pose(double theta) const {
        const double reach = R + L * std::cos(theta) - r;  // horizontal, outward from the attachment
        const double drop = std::sqrt(l * l - reach * reach);
        const double incline = std::atan2(drop, -reach);  // rod = (cos, 0, -sin)(incline) in the leg frame
        Eigen::VectorXd q = Eigen::VectorXd::Zero(12);
        for (int leg = 0; leg < 3; ++leg) {
            q[leg] = theta;
            q[3 + 2 * leg] = incline - theta;
        }
        q[9] = -incline;
        return q;
    }
};

// Loops of every kind on the tree test models, at configurations where they are not closed (for
// derivative checks): frame to frame with all six rows expressed in a moving frame, point to world in a
// permuted order, point to point in the endpoint's own frame, orientation rows alone.
inline Model skew_chain_with_loops() {
    Model m = SkewChain{}.model();  // frames world, a, b, c; point p (in c)
    m.loops = {{"weld", frame_end(3), frame_end(1), 1, {0, 1, 2, 3, 4, 5}},
               {"anchor", point_end(0), frame_end(0), 2, {2, 0}},
               {"turn", frame_end(2), frame_end(0), 0, {5, 3}}};
    return m;
}

inline Model coupled_arm_with_loops() {
    Model m = CoupledArm{}.model();  // frames world, base, upper, lower, slider, side; points tip, flag
    m.loops = {{"tips", point_end(0), point_end(1), 4, {1, 0, 2}},
               {"align", frame_end(5), frame_end(3), 3, {4, 0, 3, 5}}};
    return m;
}

}  // namespace kingen::rt::test
