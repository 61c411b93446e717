// Euler and roll-pitch-yaw angles by atan2, in the convention of the generator's symbolic inverse
// (generator/kingen/derive/orientation.cpp), written independently of it.
#include "kingen/rt/euler_angles.hpp"

#include "kingen/rt/rotation.hpp"

#include <cmath>

namespace kingen::rt {

namespace {

struct Axes {
    int i, j, k;
};

constexpr Axes axes_of[] = {
    {0, 1, 0}, {0, 1, 2}, {0, 2, 0}, {0, 2, 1}, {1, 0, 1}, {1, 0, 2},
    {1, 2, 0}, {1, 2, 1}, {2, 0, 1}, {2, 0, 2}, {2, 1, 0}, {2, 1, 2},
};
constexpr std::string_view names[] = {"xyx", "xyz", "xzx", "xzy", "yxy", "yxz", "yzx", "yzy", "zxy", "zxz", "zyx", "zyz"};

Axes axes(EulerSequence sequence) { return axes_of[static_cast<int>(sequence)]; }

Eigen::Matrix3d elementary(int axis, double angle) {
    switch (axis) {
        case 0: return rotation_x(angle);
        case 1: return rotation_y(angle);
        default: return rotation_z(angle);
    }
}

// +1 where (i, j, m) is a cyclic permutation of (x, y, z), i.e. e_i x e_j = +e_m. Every formula below is
// the xyz (or xyx) one with the signs that the orientation of (i, j, m) flips.
int parity(int i, int j) { return (j - i + 3) % 3 == 1 ? 1 : -1; }

}  // namespace

std::array<int, 3> euler_axes(EulerSequence sequence) {
    const Axes s = axes(sequence);
    return {s.i, s.j, s.k};
}

bool is_proper_euler(EulerSequence sequence) { return axes(sequence).k == axes(sequence).i; }

std::string_view euler_sequence_name(EulerSequence sequence) { return names[static_cast<int>(sequence)]; }

std::optional<EulerSequence> euler_sequence(std::string_view name) {
    for (EulerSequence sequence : euler_sequences)
        if (euler_sequence_name(sequence) == name) return sequence;
    return std::nullopt;
}

Eigen::Matrix3d euler_rotation(EulerSequence sequence, double a, double b, double c) {
    const Axes s = axes(sequence);
    return elementary(s.i, a) * elementary(s.j, b) * elementary(s.k, c);
}

Eigen::Matrix3d euler_rotation(EulerSequence sequence, const Eigen::Vector3d& angles) {
    return euler_rotation(sequence, angles[0], angles[1], angles[2]);
}

EulerAngles euler_angles(const Eigen::Matrix3d& R, EulerSequence sequence, double tolerance) {
    const Axes s = axes(sequence);
    const int i = s.i, j = s.j, m = 3 - s.i - s.j;
    const double p = parity(i, j);
    const bool proper = s.k == i;
    EulerAngles out;
    double a, b;
    if (proper) {
        // Row i of R is (cos b, ...) with sin b spread over columns j and m; b >= 0 picks one of the two
        // solutions (b, -b with a, c shifted by pi), as the generator does.
        out.distance = std::hypot(R(i, j), R(i, m));
        b = std::atan2(out.distance, R(i, i));
        a = std::atan2(R(j, i), -p * R(m, i));
    } else {
        // Entry (i, m) is p sin b; the rest of row i has length |cos b|, and cos b >= 0 picks the branch.
        out.distance = std::hypot(R(i, i), R(i, j));
        b = std::atan2(p * R(i, m), out.distance);
        a = std::atan2(-p * R(j, m), R(m, m));
    }
    out.singular = out.distance < tolerance;
    if (out.singular) {
        // With c = 0, R = R_i(a) R_j(b), whose j-th column is R_i(a) e_j = cos(a) e_j + p sin(a) e_m:
        // it holds a alone, whatever b is.
        out.angles = {std::atan2(p * R(m, j), R(j, j)), b, 0.0};
        return out;
    }
    // c from M = R_i(a)^T R = R_j(b) R_k(c), as the slides solve it (multiplying by R_1^-1): row j of M is
    // row j of R_k(c) alone. For an exact rotation this is the generator's atan2(R(i,j), p R(i,m))
    // (proper) or atan2(-p R(i,j), R(i,i)) (Tait-Bryan); but near the singular set, where a is
    // ill-conditioned (a ratio of two small entries), this c makes up for a's error, so R is still
    // reproduced to rounding.
    const double ca = std::cos(a), sa = std::sin(a);
    const auto M = [&](int column) { return ca * R(j, column) + p * sa * R(m, column); };  // row j of M
    const double c = proper ? std::atan2(-p * M(m), M(j)) : std::atan2(p * M(i), M(j));
    out.angles = {a, b, c};
    return out;
}

Eigen::Matrix3d rpy_rotation(double roll, double pitch, double yaw) {
    return rotation_z(yaw) * rotation_y(pitch) * rotation_x(roll);
}

RollPitchYaw rpy_angles(const Eigen::Matrix3d& R, double tolerance) {
    // Rz(yaw) Ry(pitch) Rx(roll) is zyx about moving axes with (a, b, c) = (yaw, pitch, roll); its
    // convention c = 0 on the singular set is the slides' choice alpha = 0 (roll) in their example.
    const EulerAngles zyx = euler_angles(R, EulerSequence::zyx, tolerance);
    RollPitchYaw out;
    out.roll = zyx.angles[2];
    out.pitch = zyx.angles[1];
    out.yaw = zyx.angles[0];
    out.distance = zyx.distance;
    out.singular = zyx.singular;
    return out;
}

}  // namespace kingen::rt
