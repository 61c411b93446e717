// KDL chains of the UR5 and the Panda built from the makers' published DH tables (not from kingen's specs): the
// independent reference of tests/kernels/test_kdl.cpp and of bench/.
#pragma once

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>

#include <Eigen/Core>

namespace kingen::kernel_tests {

// UR5, standard DH (Universal Robots): each segment is Rz(q) Tz(d) Tx(a) Rx(alpha).
inline KDL::Chain ur5_dh_chain() {
    constexpr double pi = EIGEN_PI;
    const double a[] = {0, -0.425, -0.39225, 0, 0, 0};
    const double d[] = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823};
    const double alpha[] = {pi / 2, 0, 0, pi / 2, -pi / 2, 0};
    KDL::Chain chain;
    for (int i = 0; i < 6; ++i)
        chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(a[i], alpha[i], d[i], 0)));
    return chain;
}

// Panda, modified (Craig) DH (Franka): Rx(alpha) Tx(a) Rz(q) Tz(d) per joint. KDL segments start with their
// joint, so Rx(alpha) Tx(a) is a fixed segment before a RotZ segment ending in Tz(d); then the flange Tz(0.107).
inline KDL::Chain panda_dh_chain() {
    constexpr double pi = EIGEN_PI;
    const double a[] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
    const double d[] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
    const double alpha[] = {0, -pi / 2, pi / 2, pi / 2, -pi / 2, pi / 2, pi / 2};
    KDL::Chain chain;
    for (int i = 0; i < 7; ++i) {
        chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed), KDL::Frame::DH_Craig1989(a[i], alpha[i], 0, 0)));
        chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame(KDL::Vector(0, 0, d[i]))));
    }
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed), KDL::Frame(KDL::Vector(0, 0, 0.107))));
    return chain;
}

}  // namespace kingen::kernel_tests
