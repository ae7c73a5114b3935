// SPDX-License-Identifier: Apache-2.0
#pragma once
/// ∂φ/∂t at the relative-motion probe for levels 3–4 (rw2 = −(1/g) ∂φ/∂t, METHOD.md §8; `seakeep run`).
#include <limits>

#include <seakeep/core/state_archive.hpp>

namespace seakeep::cli {

/// Levels 3–4 re-panelise the hull every step, so one panel's ∂φ/∂t there carries the carry's error
/// over Δt and, at a point that was dry at an earlier step, 1.5 φ/Δt from the φ = 0 rule (METHOD.md §5),
/// and the panel nearest the probe changes from step to step (docs/validation.md, "Irregular seas at
/// levels 3–4"). `seakeep run` evaluates φ instead at one point fixed in the ship frame, the centroid
/// of the mean wetted panel nearest the probe's waterline point (the panel levels 1–2 use), by eq. (12)
/// at the point (bem::BodyNonlinearSolver::potential_at: defined whether or not the bow is in the
/// water), and ProbeRate differences those values over the samples: BDF2 where the last three samples
/// are equally spaced, a backward difference where not.
class ProbeRate {
 public:
  /// ∂φ/∂t at the point at time t from this sample's φ there; `fallback` is returned until a second
  /// sample exists.
  double update(double phi, double t, double fallback);
  /// Writes the state to a checkpoint: the last two values and their times.
  void save(StateWriter& w) const;
  /// Reads what save() wrote.
  void restore(StateReader& r);

 private:
  double phi_[2] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  double t_[2] = {0.0, 0.0};
};

}  // namespace seakeep::cli
