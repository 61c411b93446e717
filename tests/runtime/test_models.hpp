// Kinematic models from the lecture's exercises, built the way the generator's front end fills a Model.
#pragma once

#include "kingen/rt/model.hpp"

#include <Eigen/Core>

#include <utility>

namespace kingen::rt::test {

inline Affine joint(int index, double coefficient = 1.0) { return {0.0, {{index, coefficient}}}; }
inline Affine constant(double value) { return {value, {}}; }

inline Motion rotation(const Eigen::Vector3d& axis, Affine angle) {
    return {Motion::Kind::rotation, axis, std::move(angle)};
}
inline Motion translation(const Eigen::Vector3d& axis, Affine distance) {
    return {Motion::Kind::translation, axis, std::move(distance)};
}

// Aufgabe 2.4, planar two-link arm in the y-z plane; q = (phi1, phi2).
struct TwoLinkArm {
    double l1 = 1.3, l2 = 0.9, lc1 = 0.6, lc2 = 0.4;

    Model model() const {
        const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
        Model m;
        m.joint_names = {"phi1", "phi2"};
        m.frames = {{"world", -1, {}},
                    {"link1", 0, {rotation(x, joint(0))}},
                    {"link2", 1, {translation(y, constant(l1)), rotation(x, joint(1))}},
                    {"ee", 2, {translation(y, constant(l2))}}};
        m.points = {{"c1", 1, {0, lc1, 0}}, {"c2", 2, {0, lc2, 0}}};
        return m;
    }
};

// Aufgabe 2.6, tower crane; q = (phi1, l1, phi2, phi3, l2). The rope's first rotation is
// Rx(phi2 - pi/2): an affine amount with a constant.
struct TowerCrane {
    double h = 12.5;

    Model model() const {
        const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
        constexpr double half_pi = 1.570796326794896619231321691639751442;
        Model m;
        m.joint_names = {"phi1", "l1", "phi2", "phi3", "l2"};
        m.frames = {{"world", -1, {}},
                    {"tower", 0, {translation(z, constant(h)), rotation(z, joint(0))}},
                    {"trolley", 1, {translation(y, joint(1))}},
                    {"rope", 2, {rotation(x, Affine{-half_pi, {{2, 1.0}}}), rotation(z, joint(3))}},
                    {"load", 3, {translation(y, joint(4))}}};
        return m;
    }
};

// Coupled joints and a branch; q = (q0, q1, q2). q1 turns "upper" by q1 and "lower" by 0.25 - 2 q1;
// q2 both slides "slider" and turns "side", which branches off "base"; q0 enters a translation too.
struct CoupledArm {
    Model model() const {
        const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
        Model m;
        m.joint_names = {"q0", "q1", "q2"};
        m.frames = {{"world", -1, {}},
                    {"base", 0, {rotation(z, joint(0))}},
                    {"upper", 1, {translation(y, constant(0.8)), rotation(x, joint(1))}},
                    {"lower", 2, {translation(y, constant(0.6)), rotation(x, Affine{0.25, {{1, -2.0}}})}},
                    {"slider", 3, {translation(z, Affine{0.1, {{2, 0.5}, {0, -0.3}}})}},
                    {"side", 1, {translation(x, constant(0.2)), rotation(y, joint(2))}}};
        m.points = {{"tip", 4, {0, 0.4, 0.05}}, {"flag", 5, {0.1, 0, 0.3}}};
        return m;
    }
};

// Rotations and a translation about/along general axes, a frame with two rotations and one joint
// (q1) in two frames; q = (q0, q1, q2, q3).
struct SkewChain {
    Model model() const {
        const auto unit = [](double x, double y, double z) { return Eigen::Vector3d(x, y, z).normalized(); };
        Model m;
        m.joint_names = {"q0", "q1", "q2", "q3"};
        m.frames = {{"world", -1, {}},
                    {"a", 0, {rotation(unit(0.3, -0.5, 0.8), joint(0)), translation(unit(1, 2, -0.5), constant(0.5))}},
                    {"b", 1, {rotation(unit(-0.7, 0.2, 0.4), Affine{0.3, {{1, 1.5}}}),
                              translation(unit(0.2, 0.9, 0.3), joint(2))}},
                    {"c", 2, {rotation(unit(0.6, 0.6, -0.1), joint(3)), rotation(unit(0.1, -0.3, 1), joint(1, -1.0)),
                              translation(unit(-0.4, 0.1, 0.9), constant(0.7))}}};
        m.points = {{"p", 3, {0.2, -0.3, 0.4}}};
        return m;
    }
};

}  // namespace kingen::rt::test
