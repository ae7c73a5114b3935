// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Wave excitation forces X_j(ω) on the fixed mean wetted hull at zero speed, two ways:
///
/// 1. Diffraction in the time domain (King 1987, "Time-domain analysis of wave exciting forces on
///    ships and bodies", PhD thesis, Univ. of Michigan; King, Beck & Magee 1988): one run of the
///    level-1 transient solver with the body condition ∂φ/∂n = −∂φ_I/∂n for a transient incident
///    wave packet focused at the origin, force = Froude–Krylov (analytic per frequency on the mean
///    hull) + the diffraction force ρ ∬ ∂φ/∂t n dS, and X(ω) = F̂(ω)/η̂0(ω) with η0 the packet's
///    elevation at the origin: every ω in the packet's band from one run.
/// 2. The Haskind relation (Newman 1977, Marine Hydrodynamics, ch. 6; Newman 1962, J. Ship
///    Res. 6) from the radiation potentials of the impulse-response run (radiation.hpp,
///    record_potentials): X_j = iωρ ∬ (φ_I n_j − φ_j ∂φ_I/∂n) dS, no diffraction solution needed.
///
/// Conventions (WAMIT's, so the .3 files need no conversion): time factor e^{iωt}; the incident
/// wave of unit amplitude has the elevation η = Re(e^{iωt − ik(x cos β + y sin β)}), i.e.
/// Re(A e^{iωt}) with A = 1 at the origin, and the potential φ_I = Re((ig/ω) e^{kz} e^{−ik(x cos β
/// + y sin β)} e^{iωt}) (deep water, k = ω²/g); β, the heading, is the direction the waves travel
/// to, measured from +x towards +y (β = 0: following waves from −x, β = 180°: head seas on a ship
/// whose bow points to +x). The force is F_j(t) = Re(X_j e^{iωt}) per unit wave amplitude,
/// X_j = |X_j| e^{iδ}: δ > 0 means the force leads the crest at the origin. Moments about
/// `reference` (generalised normals n_4..6 = (x − reference) × n). Mesh normals point out of the
/// body; the force on the body is −∬ p n dS with p = −ρ ∂φ/∂t.
#include <array>
#include <complex>
#include <vector>

#include <seakeep/bem/radiation.hpp>
#include <seakeep/bem/rankine_system.hpp>
#include <seakeep/core/constants.hpp>
#include <seakeep/core/progress.hpp>
#include <seakeep/geometry/panel_mesh.hpp>

namespace seakeep::bem {

/// One complex amplitude per mode (surge, sway, heave, roll, pitch, yaw).
using Vec6c = Eigen::Matrix<std::complex<double>, 6, 1>;

/// The transient incident wave: a linear deep-water wave group with the amplitude spectrum
///   a(ω) = (ω/ω_p)² exp(1 − (ω/ω_p)²)  [m per rad/s, peak 1 at ω_p],
/// focused at the origin at t0: η(x, y, t) = ∫ a(ω) cos(ω(t − t0) − k(x cos β + y sin β)) dω,
/// discretised as components ω_n = nΔω up to 5 ω_p (a < 10⁻⁹ beyond). The spectrum vanishes like
/// ω² at ω = 0 and decays like a Gaussian above ω_p, so η at the origin decays like
/// exp(−ω_p²(t − t0)²/4): the packet is a pulse of half-width ≈ 8.5/ω_p about t0, and it is ≥ 10 %
/// of its peak for 0.2 ≤ ω/ω_p ≤ 2.2 (a usable band of 11:1 in frequency from one run).
struct WavePacket {
  double peak_frequency = 0.0;  ///< ω_p [rad/s]
  double focus_time = 0.0;      ///< t0 [s]
  double heading = 0.0;         ///< β [rad]
  double g = default_gravity;   ///< gravity of the deep-water dispersion k = ω²/g [m/s²]
  std::vector<double> omega;      ///< component frequencies [rad/s]
  std::vector<double> amplitude;  ///< component amplitudes a(ω_n) Δω [m]
  /// Elevation at the origin [m].
  [[nodiscard]] double elevation(double t) const;
};

/// a(ω)/a(ω_p), the packet's relative amplitude at ω (the reliability of F̂/η̂0 there).
double packet_spectrum(double omega, double peak_frequency);

/// Builds the packet: components with spacing Δω = 2π / period (the discrete packet repeats with
/// that period; it must exceed the run by a margin, see diffraction_run).
WavePacket make_wave_packet(double peak_frequency, double focus_time, double heading_rad, double period,
                            double g = default_gravity);

/// The earliest focus time t0 [s] at which the packet is below 10⁻⁶ of its peak on the whole hull
/// at t = 0: max(8.5/ω_p, 9 R ω_p/g), R the largest |x cos β + y sin β| over the mesh vertices
/// (the upstream hull meets the dispersed components of frequency g t/(2R) first).
double packet_focus_time(const geometry::PanelMesh& wetted, double heading_deg, double peak_frequency,
                         double g = default_gravity);
/// The time by which the packet has passed the origin: t0 + 8.5/ω_p.
double packet_passage_end(double focus_time, double peak_frequency);

/// Options of a time-domain diffraction run.
struct DiffractionOptions {
  double dt = 0.0;            ///< time step [s]
  double duration = 0.0;      ///< record length [s]; must reach past t0 + 8.5/ω_p
  double heading_deg = 0.0;   ///< wave heading β [deg] (see the file comment)
  double peak_frequency = 0.0;  ///< ω_p of the packet [rad/s] (required)
  /// Focus time t0 [s]; 0: the smallest t0 at which the packet is below 10⁻⁶ of its peak on the
  /// whole hull at t = 0: max(8.5/ω_p, 9 R ω_p/g), R the largest |x cos β + y sin β| on the hull.
  double focus_time = 0.0;
  double g = default_gravity;                ///< gravitational acceleration [m/s²]
  double rho = default_sea_water_density;    ///< water density [kg/m³]
  Vec3 reference = Vec3::Zero();  ///< point the moments refer to
  /// Largest memory of the run [bytes] (HistoryOptions::memory_budget_bytes): a run over it is
  /// refused with a ResourceError before the assembly.
  std::size_t memory_budget_bytes = std::size_t{4} << 30;
  bool allow_kernel_table = true;  ///< as RadiationOptions::allow_kernel_table
  LidOptions lid;                  ///< as RadiationOptions::lid
  int near_quadrature = 1;         ///< as RadiationOptions::near_quadrature
  ProgressReporter progress;  ///< optional: called with "diffraction" and the fraction of steps done
};

/// The record of a diffraction run: the incident elevation at the origin and the diffraction
/// potential's moment Ψ_j(t) = Σ_i φ_i n_j,i a_i on the panels (the diffraction force is
/// F_D = ρ dΨ/dt), with the panel data for the Froude–Krylov part.
struct DiffractionRecord {
  double dt = 0.0;                         ///< time step Δt of the run [s]
  double rho = default_sea_water_density;  ///< water density of the run [kg/m³]
  double g = default_gravity;              ///< gravitational acceleration of the run [m/s²]
  Vec3 reference = Vec3::Zero();           ///< point the moments and modes n_4..6 refer to [m]
  WavePacket packet;                       ///< the incident wave packet of the run
  std::vector<double> elevation;  ///< η0(t_m), m = 0..M
  std::vector<Vec6> potential_moment;  ///< Ψ(t_m) [m⁵/s, m⁶/s]
  std::vector<Vec6> diffraction_force;  ///< F_D(t_m) = ρ dΨ/dt by second-order differences [N, N m]
  Points collocation;   ///< panel collocation points
  Eigen::MatrixXd modes;  ///< N × 6 generalised normals about `reference`
  Eigen::VectorXd areas;  ///< N panel areas [m²]
};

/// Runs the diffraction problem with the wave packet through TransientSolver. Input errors
/// (Δt ≤ 0, ω_p ≤ 0, a record too short for the packet, a budget too small) before any work.
DiffractionRecord diffraction_run(const geometry::PanelMesh& wetted, const DiffractionOptions& options);

/// Excitation per unit wave amplitude at a list of frequencies, split in its parts.
struct ExcitationCoefficients {
  std::vector<double> omega;         ///< frequencies ω [rad/s]
  double heading_deg = 0.0;          ///< wave heading β [deg] (see the file comment)
  std::vector<Vec6c> total;          ///< X_j(ω) = froude_krylov + diffraction, per ω [N/m, N m/m]
  std::vector<Vec6c> froude_krylov;  ///< Froude–Krylov part X_FK,j(ω), per ω [N/m, N m/m]
  std::vector<Vec6c> diffraction;  ///< scattering part (diffraction run) or the Haskind term
  /// Relative packet amplitude at each ω (diffraction only; 1 for Haskind): the excitation is
  /// the ratio F̂/η̂0 and loses accuracy where this is small.
  std::vector<double> packet_level;
  std::array<bool, 6> modes{true, true, true, true, true, true};  ///< modes with a result
};

/// X(ω) from a diffraction record: X_D = ρ (iω Ψ̂ + Ψ(T) e^{−iωT} − Ψ(0)) / η̂0 with the
/// transforms of the piecewise-linear records (the same quadrature for both, so its bias cancels),
/// plus the analytic Froude–Krylov part. Throws when ω is outside the packet's band
/// (packet_spectrum < min_level).
ExcitationCoefficients excitation_from_diffraction(const DiffractionRecord& record, const std::vector<double>& omega,
                                                   double min_level = 0.05);

/// Froude–Krylov force per unit amplitude at ω on panels (one-point quadrature at the collocation
/// points, like the solver): X_FK,j = −ρ g Σ_i e^{k z_i − ik x'_i} n_j,i a_i.
Vec6c froude_krylov(const Points& collocation, const Eigen::MatrixXd& modes, const Eigen::VectorXd& areas, double omega,
                    double heading_rad, double g, double rho);

/// X(ω) by the Haskind relation from an impulse-response run with record_potentials:
/// X_j = X_FK,j + ρ g k Σ_i φ_j,i (n_z − i(n_x cos β + n_y sin β))_i e^{k z_i − ik x'_i} a_i
/// (the scattering part iωρ ∬ φ_S n_j = −iωρ ∬ φ_j ∂φ_I/∂n by Green's theorem). Modes the run did
/// not force are left zero and marked in `modes`.
ExcitationCoefficients excitation_haskind(const RadiationIrf& irf, const std::vector<double>& omega, double heading_deg);

}  // namespace seakeep::bem
