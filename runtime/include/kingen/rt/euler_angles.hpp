// Euler angles: rotation matrix <-> the twelve sequences about moving axes (lecture 2.17) and roll-pitch-yaw (2.19).
#pragma once

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string_view>

namespace kingen::rt {

// A sequence ijk about moving axes: R = R_i(a) R_j(b) R_k(c), each rotation about an axis of the frame
// the previous ones produced (the lecture's Rz(phi) Ry'(theta) Rz''(psi) is zyz). Proper Euler
// sequences repeat the first axis (k = i), Tait-Bryan sequences use all three (k != i, j).
enum class EulerSequence { xyx, xyz, xzx, xzy, yxy, yxz, yzx, yzy, zxy, zxz, zyx, zyz };

inline constexpr std::array<EulerSequence, 12> euler_sequences = {
    EulerSequence::xyx, EulerSequence::xyz, EulerSequence::xzx, EulerSequence::xzy,
    EulerSequence::yxy, EulerSequence::yxz, EulerSequence::yzx, EulerSequence::yzy,
    EulerSequence::zxy, EulerSequence::zxz, EulerSequence::zyx, EulerSequence::zyz};

// The axes (0 = x, 1 = y, 2 = z) of the first, second and third rotation.
std::array<int, 3> euler_axes(EulerSequence sequence);
bool is_proper_euler(EulerSequence sequence);  // first axis = third axis

// "zyz" and back; nullopt for anything that is not one of the twelve names.
std::string_view euler_sequence_name(EulerSequence sequence);
std::optional<EulerSequence> euler_sequence(std::string_view name);

// R = R_i(a) R_j(b) R_k(c).
Eigen::Matrix3d euler_rotation(EulerSequence sequence, double a, double b, double c);
Eigen::Matrix3d euler_rotation(EulerSequence sequence, const Eigen::Vector3d& angles);

// The angles of an Euler sequence, in the generator's convention (kingen print --rotation --as <ijk>),
// so that runtime and generated kernels agree:
//   proper Euler:  b in [0, pi],        singular where sin b = 0 (first and third axes coincide);
//   Tait-Bryan:    b in [-pi/2, pi/2],  singular where cos b = 0 (gimbal lock);
//   a, c in [-pi, pi].
// On the singular set only a + c or a - c is determined (Loesung 2.2, 2.3); there c = 0 is chosen and
// `singular` is set. Never NaN for a rotation matrix.
struct EulerAngles {
    Eigen::Vector3d angles = Eigen::Vector3d::Zero();  // (a, b, c)
    // |sin b| (proper Euler) or |cos b| (Tait-Bryan) from R: the distance to the singular set.
    double distance = 0;
    bool singular = false;  // distance < tolerance: the convention c = 0 was used
};

// The default tolerance is the generated kernels' threshold, Eigen::NumTraits<double>::dummy_precision()
// (1e-12): below it the regular formulas would divide rounding errors by each other. R must be a rotation
// matrix (orthonormal, det +1, to rounding); nothing is checked.
EulerAngles euler_angles(const Eigen::Matrix3d& R, EulerSequence sequence,
                         double tolerance = Eigen::NumTraits<double>::dummy_precision());

// Roll-pitch-yaw about the fixed axes x, y, z (the slides' "Roll-Pitch-Yaw" example and URDF's rpy):
//   R = Rz(yaw) Ry(pitch) Rx(roll)   (lecture 2.19 with roll = psi, pitch = theta, yaw = phi),
// the moving-axes sequence zyx read backwards. The fields are named by axis as URDF and the slides'
// (alpha, beta, gamma) do; note that lecture notes section 2.3.2 calls the angle about x "yaw" and the one
// about z "roll", the other way round.
struct RollPitchYaw {
    double roll = 0;   // alpha, about x, in [-pi, pi]
    double pitch = 0;  // beta, about y, in [-pi/2, pi/2]
    double yaw = 0;    // gamma, about z, in [-pi, pi]
    double distance = 0;    // |cos pitch| from R
    bool singular = false;  // cos pitch = 0 (distance < tolerance): roll = 0 was chosen, yaw carries the rest

    Eigen::Vector3d vector() const { return {roll, pitch, yaw}; }
};

Eigen::Matrix3d rpy_rotation(double roll, double pitch, double yaw);
RollPitchYaw rpy_angles(const Eigen::Matrix3d& R, double tolerance = Eigen::NumTraits<double>::dummy_precision());

}  // namespace kingen::rt
