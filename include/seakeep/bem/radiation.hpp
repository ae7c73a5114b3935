// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Radiation impulse-response functions from the time-domain solver (zero or forward speed), and their
/// transforms to added mass A(ω) and damping B(ω) (Cummins 1962; Ogilvie 1964):
///   F_j(t) = −A∞_jk ẍ_k − ∫0^t K_jk(t − τ) ẋ_k(τ) dτ,
///   B_jk(ω) = ∫0^∞ K_jk(t) cos ωt dt,   A_jk(ω) = A∞_jk − (1/ω) ∫0^∞ K_jk(t) sin ωt dt.
/// On request (RadiationOptions::record_potentials) the run keeps the panel potentials of each
/// mode's impulse response, φ_k(t) = φ∞_k δ(t) + χ_k(t), whose transform is the frequency-domain
/// radiation potential per unit velocity, φ_k(ω) = φ∞_k + ∫0^∞ χ_k(t) e^{−iωt} dt (time factor
/// e^{iωt}, velocity Re(U e^{iωt}), ∂φ_k/∂n = n_k with n out of the body); with it
/// A_jk − i B_jk/ω = −ρ ∬ φ_k n_j dS, and the Haskind relation gives the excitation force without
/// a diffraction run (excitation.hpp).
#include <array>
#include <complex>
#include <vector>

#include <seakeep/bem/convolution_history.hpp>
#include <seakeep/bem/rankine_system.hpp>
#include <seakeep/core/progress.hpp>

namespace seakeep::bem {

/// How the −U ∂φ/∂x part of the earth-frame pressure enters the forces at forward speed.
enum class SpeedPressure {
  /// −ρ U ∬ ∂φ/∂x n_j dS, ∂φ/∂x from the integral relation on the panels: the linearised Bernoulli
  /// pressure of the uniform-stream (Neumann–Kelvin) problem as the paper applies it (the default).
  bernoulli,
  /// −ρ U ∬ φ m_j dS with m_5 = n_z, m_6 = −n_y, m_1..4 = 0: Tuck's theorem (Ogilvie & Tuck 1969)
  /// applied to that term, as strip theory does (Salvesen, Tuck & Faltinsen 1970). Exact for a steady
  /// flow tangent to the hull; for the uniform stream it differs from the direct form by
  /// ρ U ∬ n_x (r × ∇φ)_y dS in pitch (φ = 0 on the waterline), which is not small even for
  /// slender hulls: tests/bem/test_timman_newman.cpp measures it.
  tuck,
};

/// Options of a radiation impulse-response run.
struct RadiationOptions {
  double dt = 0.0;        ///< time step [s]
  double duration = 0.0;  ///< length of the impulse response [s]
  double g = default_gravity;              ///< gravitational acceleration [m/s²]
  double rho = default_sea_water_density;  ///< water density [kg/m³]
  Vec3 reference = Vec3::Zero();                    ///< point the moments and rotations refer to
  std::array<bool, 6> modes{true, true, true, true, true, true};  ///< modes to force
  /// Largest memory of the run [bytes] (HistoryOptions::memory_budget_bytes): a run over it is
  /// refused with a ResourceError before the assembly.
  std::size_t memory_budget_bytes = std::size_t{4} << 30;
  ProgressReporter progress;                        ///< optional
  /// Use the tabulated kernel when it pays off (kernel_table_pays_off); false: always exact.
  bool allow_kernel_table = true;
  /// Interior lid against the irregular frequencies (off by default; rankine_system.hpp).
  LidOptions lid;
  /// Near-pair quadrature of the memory coefficients (HistoryOptions::near_quadrature).
  int near_quadrature = 1;
  /// Precision of the cached memory coefficients (HistoryOptions::storage): single halves the
  /// memory of a long run (error 2.4e-7 of the run's maximum, tests/bem/test_blocked_memory.cpp).
  CoefficientStorage storage = CoefficientStorage::double_precision;
  /// Forward speed U [m/s] along +x (earth frame, x = x* + U t; HistoryOptions::speed). 0
  /// (default): the zero-speed responses. At speed the body condition is the velocity impulse
  /// ∂φ/∂n = n_k δ(t) alone (the steady U n_x and the Neumann–Kelvin m-terms, U-proportional
  /// displacement responses, are left to the caller), and the force on the moving panels uses the
  /// earth-frame pressure −ρ ∂φ/∂t = −ρ (dφ/dt − U ∂φ/∂x), dφ/dt following the panel.
  double speed = 0.0;
  /// The waterline line integral of eq. (12) at speed (HistoryOptions::waterline_integral).
  bool waterline_integral = true;
  /// The form of the −U ∂φ/∂x pressure term at speed (SpeedPressure).
  SpeedPressure speed_pressure = SpeedPressure::bernoulli;
  /// Keep φ∞ and the memory potential χ(t_m) on the body panels of every forced mode
  /// (N × 6 doubles per step; RadiationIrf::potential_*), for radiation_potentials and Haskind.
  bool record_potentials = false;
};

/// A∞ and K(t) at t_m = m Δt, m = 0..M; columns of modes not forced are zero.
struct RadiationIrf {
  double dt = 0.0;                ///< time step Δt of the samples K(t_m) [s]
  Vec3 reference = Vec3::Zero();  ///< point the moments and rotations refer to [m]
  Mat6 added_mass_infinite = Mat6::Zero();  ///< A∞ [kg, kg m, kg m²]
  std::vector<Mat6> kernel;                 ///< K(t_m) [N/m, ...]
  double speed = 0.0;                       ///< forward speed U of the run [m/s]
  /// B∞_jk = ρ U ∬ ∂φ∞_k/∂x n_j dS (or ρ U ∬ φ∞_k m_j dS with SpeedPressure::tuck): the
  /// impulsive potential's −U ∂φ/∂x pressure, a force
  /// −B∞ ẋ at speed (zero at U = 0), so F = −A∞ ẍ − B∞ ẋ − ∫ K ẋ dτ.
  Mat6 damping_infinite = Mat6::Zero();
  std::array<bool, 6> modes{};  ///< the modes forced in the run (the others' columns are zero)
  /// Recorded potentials (RadiationOptions::record_potentials; empty otherwise), body panels only:
  /// φ∞ (N × 6, the Rankine response to a unit velocity impulse, column k for mode k) and the
  /// memory part χ(t_m) (N × 6 for m = 0..M, χ(0) = 0); columns of modes not forced are zero.
  Eigen::MatrixXd potential_infinite;
  std::vector<Eigen::MatrixXd> potential_memory;  ///< χ(t_m), m = 0..M, N × 6 each (see above)
  /// The panels the potentials live on: collocation points, unit normals (out of the body), areas.
  Points collocation;
  Points normals;         ///< N × 3 unit normals, out of the body
  Eigen::VectorXd areas;  ///< N panel areas [m²]
  double rho = default_sea_water_density;  ///< of the run [kg/m³]
  double g = default_gravity;              ///< of the run [m/s²]
};

/// Runs the impulse-response problem: a velocity impulse in each forced mode at t = 0. The
/// impulsive part is the Rankine solution φ∞ (φ = 0 on z = 0); the memory part follows from the
/// convolution of the transient Green function with the source history, trapezoidal in time.
RadiationIrf radiation_irf(const geometry::PanelMesh& wetted, const RadiationOptions& options);

/// Added mass and damping at the frequencies ω [rad/s] from an impulse response, integrating the
/// piecewise-linear K(t) exactly against cos ωt and sin ωt up to the end of the record:
/// A(ω) = A∞ − (1/ω) ∫ K sin ωt dt, B(ω) = B∞ + ∫ K cos ωt dt (B∞ = 0 at zero speed), so that the
/// force of a motion x = Re(X e^{iωt}) is F = Re(−(−ω² A + iω B) X e^{iωt}). At speed these are
/// the responses to the velocity body condition alone; add_m_terms adds the Neumann–Kelvin
/// m-terms.
struct FrequencyCoefficients {
  std::vector<double> omega;     ///< frequencies ω [rad/s]
  std::vector<Mat6> added_mass;  ///< A(ω), one per ω [kg, kg m, kg m²]
  std::vector<Mat6> damping;     ///< B(ω), one per ω [kg/s, kg m/s, kg m²/s]
};
/// A(ω) and B(ω) of `irf` at the frequencies ω [rad/s], as described at FrequencyCoefficients;
/// throws ParameterError for an ω that is not positive.
FrequencyCoefficients frequency_coefficients(const RadiationIrf& irf, const std::vector<double>& omega);

/// The Neumann–Kelvin coefficients at forward speed U from the velocity-impulse ones: the body
/// condition's m-term U(θ n_z − ψ n_y) (the same as the time-domain force model's,
/// forces::PotentialModelOptions::m_terms) makes a pitch θ act as a heave velocity U θ and a yaw ψ
/// as a sway velocity −U ψ, so that, by linearity,
///   A_j5 −= U B_j3 / ω²,  B_j5 += U A_j3,   A_j6 += U B_j2 / ω²,  B_j6 −= U A_j2
/// (the strip-theory forms of Salvesen, Tuck & Faltinsen 1970 have the same m-term parts). Needs the
/// sway and heave columns (zero where they were not forced). U = 0 returns the input.
FrequencyCoefficients add_m_terms(const FrequencyCoefficients& velocity, double speed);

/// The zero-frequency limit A(0) = A∞ − ∫0^T t K(t) dt (the ω → 0 limit of
/// frequency_coefficients, piecewise-linear K; exact only as far as K has decayed by the end of
/// the record). Written as WAMIT's PER = −1 row, which HydroDyn requires.
Mat6 zero_frequency_added_mass(const RadiationIrf& irf);

/// Frequency-domain radiation potentials per unit velocity on the body panels at ω > 0 (N × 6,
/// complex; time factor e^{iωt}): φ_k(ω) = φ∞_k + ∫0^T χ_k(t) e^{−iωt} dt, the piecewise-linear
/// χ integrated exactly as in frequency_coefficients. Needs a run with record_potentials.
Eigen::MatrixXcd radiation_potentials(const RadiationIrf& irf, double omega);

/// Weights w_m with ∫0^{MΔt} f(t) e^{−iωt} dt = Σ_m w_m f(t_m) for f linear between the samples
/// t_m = mΔt, m = 0..M (exact for the interpolant; ω > 0).
std::vector<std::complex<double>> piecewise_linear_fourier_weights(double omega, double dt, int steps);

}  // namespace seakeep::bem
