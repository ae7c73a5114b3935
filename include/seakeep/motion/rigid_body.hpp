// SPDX-License-Identifier: Apache-2.0
#pragma once
/// The 6-DOF rigid-body dynamic system of Singh & Sen (2007) eqs. (1)–(2), with the impulsive
/// added mass on the left-hand side (METHOD.md §5, Decision) and frozen degrees of freedom.
#include <array>

#include <seakeep/forces/force_model.hpp>
#include <seakeep/motion/integrator.hpp>

namespace seakeep::motion {

/// Euler-angle rates from the body-frame angular velocity, dΘ/dt = [TΘ] Ω' for R = Rz(ψ) Ry(θ) Rx(φ):
/// [TΘ] = [[1, sφ tθ, cφ tθ], [0, cφ, −sφ], [0, sφ/cθ, cφ/cθ]]. Throws ParameterError at |θ| = π/2.
Mat3 euler_rate_matrix(const Vec3& angles);

/// State y = (ξ (6), w (6)): ξ the displacements of G (earth axes, Euler angles), w = (v_G, Ω) in
/// the earth frame. Equations:
///   (M_rb(Θ) + A∞) dw/dt = F(t, ξ, w) − (0, Ω × (I_e Ω)),   I_e = R I' Rᵀ,
///   dx_G/dt = v_G,  dΘ/dt = [TΘ] Rᵀ Ω,
/// which are (1)–(2) written in the earth frame (m du/dt + Ω × m u = F' is m dv_G/dt = F rotated).
/// With `small_motion` (level 1): I_e = I', no gyroscopic term, dΘ/dt = Ω. Frozen DOFs keep
/// ξ_k = w_k = 0: the equations are solved for the free block of M + A∞ only.
class RigidBodySystem final : public DynamicSystem {
 public:
  /// The body under `model` (kept by reference: it must outlive the system) with `mass`; DOFs with
  /// free_dofs false stay frozen; small_motion: the level-1 equations. ParameterError for mass ≤ 0.
  RigidBodySystem(forces::ForceModel& model, const forces::MassProperties& mass,
                  const std::array<bool, 6>& free_dofs, bool small_motion);

  [[nodiscard]] Index size() const override { return 12; }
  [[nodiscard]] Index position_size() const override { return 6; }
  void derivative(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) override;
  void position_rate(const Eigen::VectorXd& y, Eigen::VectorXd& dqdt) override;
  void accept(double t, const Eigen::VectorXd& y) override;

  /// Forces and acceleration dw/dt at (t, y), as derivative() computes them.
  void evaluate(double t, const Eigen::VectorXd& y, forces::ForceBreakdown* forces, Vec6* acceleration);
  /// dξ/dt from y (Euler-angle rates).
  [[nodiscard]] Vec6 displacement_rate(const Eigen::VectorXd& y) const;
  /// Forces and dw/dt at the last accepted state.
  [[nodiscard]] const forces::ForceBreakdown& accepted_forces() const noexcept { return accepted_forces_; }
  /// dw/dt = d(v_G, Ω)/dt at the last accepted state, earth frame [m/s², rad/s²] (0 for frozen DOFs).
  [[nodiscard]] const Vec6& accepted_acceleration() const noexcept { return accepted_acceleration_; }

 private:
  forces::ForceModel& model_;
  forces::MassProperties mass_;
  std::array<bool, 6> free_;
  bool small_motion_;
  forces::ForceBreakdown accepted_forces_;
  Vec6 accepted_acceleration_ = Vec6::Zero();
};

}  // namespace seakeep::motion
