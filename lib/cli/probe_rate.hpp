// SPDX-License-Identifier: Apache-2.0
#pragma once
/// ∂φ/∂t at the relative-motion probe for levels 3–4 (rw2 = −(1/g) ∂φ/∂t, METHOD.md §8; `seakeep run`).
#include <limits>

#include <Eigen/Core>

#include <seakeep/core/state_archive.hpp>
#include <seakeep/core/types.hpp>

namespace seakeep::cli {

/// Levels 3–4 re-panelise the hull every step, so one panel's ∂φ/∂t there carries the carry's error
/// over Δt and, at a point that was dry at an earlier step, 1.5 φ/Δt from the φ = 0 rule (METHOD.md §5),
/// and the panel nearest the probe changes from step to step (docs/validation.md, "Irregular seas at
/// levels 3–4"). ProbeRate fits φ itself (bem::carry_to_points' local linear fit) at one fixed point of
/// the ship frame — the centroid of the panel nearest the probe at the first sample, with its normal
/// (the hull at rest: the panel levels 1–2 use) — and differences the fitted values over the samples:
/// BDF2 where the last three samples are equally spaced, a backward difference where not.
class ProbeRate {
 public:
  /// ∂φ/∂t at the fit point at time t from one sample's panel values (collocation points, normals, φ;
  /// the same frame every sample). `nearest` is the panel nearest the probe now (it fixes the fit point
  /// at the first call) and `fallback` its own ∂φ/∂t, returned until a second sample exists.
  double update(const Points& collocation, const Points& normals, const Eigen::VectorXd& phi, Index nearest,
                double t, double fallback);
  /// The fit point (NaN before the first update).
  [[nodiscard]] const Vec3& point() const noexcept { return point_; }
  /// Writes the state to a checkpoint: the fit point and normal, the last two fitted values, their times.
  void save(StateWriter& w) const;
  /// Reads what save() wrote.
  void restore(StateReader& r);

 private:
  Vec3 point_ = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  Vec3 normal_ = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  double phi_[2] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  double t_[2] = {0.0, 0.0};
};

}  // namespace seakeep::cli
