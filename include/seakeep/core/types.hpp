// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Linear-algebra aliases on Eigen used by every layer; SI units throughout.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace seakeep {

/// 3-vector of doubles: a point, displacement, velocity or force in some frame [SI units].
using Vec3 = Eigen::Vector3d;
/// 3×3 matrix of doubles (rotation matrices, inertia tensors).
using Mat3 = Eigen::Matrix3d;
/// Six rigid-body components in the order surge, sway, heave, roll, pitch, yaw: displacements
/// [m, m, m, rad, rad, rad], velocities [m/s, rad/s] or forces and moments [N, N·m].
using Vec6 = Eigen::Matrix<double, 6, 1>;
/// 6×6 matrix over the six rigid-body modes, surge … yaw (mass, added mass, damping, restoring).
using Mat6 = Eigen::Matrix<double, 6, 6>;
/// Signed index and size type of Eigen (std::ptrdiff_t by default): panel, vertex and row indices.
using Index = Eigen::Index;

/// N×3 row-major array of points or vectors (one per row), the layout panel kernels stream through.
using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// A rigid-body pose: x_earth = rotation * x_body + translation.
struct Pose {
  Mat3 rotation = Mat3::Identity();  ///< rotation from body-fixed to earth-fixed axes
  Vec3 translation = Vec3::Zero();   ///< earth-frame position of the body-frame origin [m]

  /// Earth-frame position of the body-frame point `x_body` [m].
  [[nodiscard]] Vec3 apply(const Vec3& x_body) const { return rotation * x_body + translation; }
  /// Earth-frame components of the body-frame vector `v_body` (rotation only, no translation).
  [[nodiscard]] Vec3 apply_vector(const Vec3& v_body) const { return rotation * v_body; }
  /// Whether rotation and translation are exactly the identity and zero (no tolerance).
  [[nodiscard]] bool is_identity() const {
    return rotation == Mat3::Identity() && translation == Vec3::Zero();
  }

  /// Pose from the six rigid-body displacements (surge, sway, heave, roll φ, pitch θ, yaw ψ) of a
  /// reference point `ref` on the body, with the rotation R = Rz(ψ) Ry(θ) Rx(φ) (the z-y-x Euler
  /// sequence of Singh & Sen 2007 eq. (2), [Tx]). Positive pitch puts the bow down (right-handed
  /// rotation about +y with x forward and z up).
  static Pose from_displacements(const Vec6& xi, const Vec3& ref = Vec3::Zero());
};

}  // namespace seakeep
