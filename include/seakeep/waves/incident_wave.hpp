// SPDX-License-Identifier: Apache-2.0
#pragma once
/// The incident-wave interface every wave model of seakeep::waves implements.
///
/// Conventions (all SI):
/// - Earth frame Oxyz of METHOD.md §1: x, y horizontal, z up, z = 0 the calm (mean) free surface.
/// - Heading β: the direction the wave *travels*, measured from +x towards +y. A ship advancing in +x
///   meets head seas at β = π (180°) and following seas at β = 0; beam seas from starboard (waves
///   travelling towards +y) at β = π/2. Encounter frequency ω_e = ω − k U cos β (METHOD.md §7).
/// - Phase θ = k (x cos β + y sin β) − ω t + ε: a crest passes the point where θ ≡ 0 (mod 2π).
/// - Pressure: `total_pressure` is the gauge pressure p (atmospheric pressure = 0) and
///   `dynamic_pressure` is p_d = p + ρ g z, so that p = p_d − ρ g z everywhere. Linear waves give
///   p_d = −ρ ∂φ_I/∂t; the nonlinear steady wave gives the full Bernoulli value. Above the incident
///   surface (z > η) the water is absent: velocity, acceleration, φ and ∂φ/∂t are zero, p = 0 and
///   therefore p_d = ρ g z.
/// - `acceleration` is the local (Eulerian) acceleration ∂u/∂t at the fixed point, not Du/Dt.
/// - The force layer takes ∂φ_I/∂n = ∇φ_I·n from `velocity`.
#include <seakeep/core/types.hpp>

namespace seakeep::waves {

/// Everything a wave model knows at one point and time, computed in one pass (the trigonometric
/// and exponential factors are shared between the quantities).
struct WaveState {
  double elevation = 0.0;         ///< η(x, y, t) [m] above z = 0 at the point's (x, y)
  bool wet = false;               ///< z ≤ η: the point is in the water
  Vec3 velocity = Vec3::Zero();   ///< fluid velocity ∇φ_I [m/s]
  Vec3 acceleration = Vec3::Zero();  ///< local acceleration ∂u/∂t [m/s²]
  double dynamic_pressure = 0.0;  ///< p_d = p + ρ g z [Pa]
  double total_pressure = 0.0;    ///< gauge pressure p [Pa]
  double potential = 0.0;         ///< φ_I [m²/s]
  double dphi_dt = 0.0;           ///< ∂φ_I/∂t [m²/s²]
};

/// How linear (Airy) kinematics are continued above z = 0, where linear theory is not defined.
enum class Stretching {
  /// Wheeler (1970): evaluate linear theory at z' = (z − η) d / (d + η) (deep water z' = z − η),
  /// over the whole column, so that the surface values are those of z = 0 and p = 0 at z = η.
  wheeler,
  /// First-order Taylor continuation from z = 0 for 0 < z ≤ η; exact linear theory below z = 0.
  linear_extrapolation,
  /// Linear formulas evaluated as they stand at any z ≤ η (exponential growth above z = 0).
  none,
};

/// An incident wave field: evaluated per point and time (virtual dispatch per point, not per
/// panel pair). Implementations precompute their coefficients and never allocate per call.
class IncidentWave {
 public:
  virtual ~IncidentWave() = default;

  /// Free-surface elevation η [m] above z = 0 at horizontal position (x, y) and time t.
  [[nodiscard]] virtual double elevation(double x, double y, double t) const noexcept = 0;
  /// All quantities at point x and time t (see WaveState and the file comment's conventions).
  [[nodiscard]] virtual WaveState evaluate(const Vec3& x, double t) const noexcept = 0;

  /// Gravitational acceleration g [m/s²] the wave was built with.
  [[nodiscard]] virtual double gravity() const noexcept = 0;
  /// Water density ρ [kg/m³] used for pressures.
  [[nodiscard]] virtual double density() const noexcept = 0;
  /// Water depth d [m]; +∞ for deep water.
  [[nodiscard]] virtual double depth() const noexcept = 0;
  /// Heading β [rad]: direction of propagation measured from +x towards +y.
  [[nodiscard]] virtual double heading() const noexcept = 0;

  /// Fluid velocity [m/s] (zero above the surface).
  [[nodiscard]] Vec3 velocity(const Vec3& x, double t) const noexcept { return evaluate(x, t).velocity; }
  /// Local acceleration ∂u/∂t [m/s²] (zero above the surface).
  [[nodiscard]] Vec3 acceleration(const Vec3& x, double t) const noexcept {
    return evaluate(x, t).acceleration;
  }
  /// Gauge pressure p [Pa]; zero above the surface.
  [[nodiscard]] double total_pressure(const Vec3& x, double t) const noexcept {
    return evaluate(x, t).total_pressure;
  }
  /// Dynamic pressure p_d = p + ρ g z [Pa].
  [[nodiscard]] double dynamic_pressure(const Vec3& x, double t) const noexcept {
    return evaluate(x, t).dynamic_pressure;
  }
  /// Incident potential φ_I [m²/s] (zero above the surface).
  [[nodiscard]] double potential(const Vec3& x, double t) const noexcept { return evaluate(x, t).potential; }
  /// ∂φ_I/∂t [m²/s²] (zero above the surface).
  [[nodiscard]] double dphi_dt(const Vec3& x, double t) const noexcept { return evaluate(x, t).dphi_dt; }

 protected:
  IncidentWave() = default;
  /// Copyable by derived waves only (protected: no slicing through the interface).
  IncidentWave(const IncidentWave&) = default;
  /// Copy-assignable by derived waves only (protected: no slicing through the interface).
  IncidentWave& operator=(const IncidentWave&) = default;
  /// Movable by derived waves only (protected: no slicing through the interface).
  IncidentWave(IncidentWave&&) = default;
  /// Move-assignable by derived waves only (protected: no slicing through the interface).
  IncidentWave& operator=(IncidentWave&&) = default;
};

}  // namespace seakeep::waves
