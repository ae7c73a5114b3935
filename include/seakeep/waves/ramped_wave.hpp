// SPDX-License-Identifier: Apache-2.0
#pragma once
/// A wave switched on smoothly: the wrapped field times r(t) = ½ (1 − cos(π t / T_r)) for
/// t < T_r and 1 after, so that a simulation started from rest is not hit by a sudden wave (the
/// usual start of time-domain seakeeping runs). During the ramp the time derivatives carry the
/// r'(t) terms of linear superposition (∂(rφ)/∂t = r ∂φ/∂t + r' φ); the stretching above z = 0 is
/// that of the wrapped wave applied to r η, which is exact only once the ramp is over.
#include <memory>

#include <seakeep/waves/incident_wave.hpp>

namespace seakeep::waves {

/// An incident wave ramped up over T_r [s] from t = 0: the wrapped wave's elevation, velocity,
/// potential and dynamic pressure times r(t) (0 for t ≤ 0), plus the r'(t) terms in ∂u/∂t, ∂φ/∂t
/// and the pressure (see the file comment).
class RampedWave final : public IncidentWave {
 public:
  /// ParameterError for a null wave or a ramp time that is negative or not finite (0: no ramp).
  RampedWave(std::shared_ptr<const IncidentWave> wave, double ramp_time);

  /// r(t) and r'(t).
  [[nodiscard]] double factor(double t) const noexcept;
  /// r'(t) = dr/dt [1/s]; 0 outside 0 < t < T_r.
  [[nodiscard]] double factor_rate(double t) const noexcept;

  [[nodiscard]] double elevation(double x, double y, double t) const noexcept override;
  [[nodiscard]] WaveState evaluate(const Vec3& x, double t) const noexcept override;
  [[nodiscard]] double gravity() const noexcept override { return wave_->gravity(); }
  [[nodiscard]] double density() const noexcept override { return wave_->density(); }
  [[nodiscard]] double depth() const noexcept override { return wave_->depth(); }
  [[nodiscard]] double heading() const noexcept override { return wave_->heading(); }

 private:
  std::shared_ptr<const IncidentWave> wave_;
  double ramp_;
};

}  // namespace seakeep::waves
