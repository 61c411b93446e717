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

}  // namespace kingen::rt::test
