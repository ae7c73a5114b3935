// SPDX-License-Identifier: Apache-2.0
#include <seakeep/bem/excitation.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

#include <seakeep/bem/convolution_history.hpp>
#include <seakeep/bem/transient_solver.hpp>
#include <seakeep/core/error.hpp>
#include <seakeep/green/transient_table.hpp>

namespace seakeep::bem {

namespace {

using Complex = std::complex<double>;
constexpr Complex I(0.0, 1.0);

/// Half-width of the packet about t0 in units of 1/ω_p: |η0| < 10⁻⁶ of its peak beyond it
/// (η0 ∝ (1 − ω_p²τ²/2) exp(−ω_p²τ²/4) for the continuous spectrum).
constexpr double packet_half_width = 8.5;
/// Components up to this multiple of ω_p (a < 10⁻⁹ beyond).
constexpr double packet_top = 5.0;
/// The upstream part of the hull (x' = x cos β + y sin β < 0) meets the packet's dispersed
/// components of frequency g t / (2|x'|) first; at t = 0 those must be above this multiple of ω_p,
/// where a < 10⁻⁷: t0 ≥ 2 × 4.5 |x'| ω_p / g.
constexpr double upstream_factor = 9.0;

/// e^{k z − i k x'} at the collocation points.
Eigen::VectorXcd incident_factor(const Points& points, double k, double heading_rad) {
  const double c = std::cos(heading_rad), s = std::sin(heading_rad);
  Eigen::VectorXcd e(points.rows());
  for (Index i = 0; i < points.rows(); ++i) {
    const double xp = points(i, 0) * c + points(i, 1) * s;
    e(i) = std::exp(k * points(i, 2)) * std::exp(-I * (k * xp));
  }
  return e;
}

/// n_z − i (n_x cos β + n_y sin β): ∂/∂n of e^{kz − ikx'} is k times this times the factor.
Eigen::VectorXcd incident_normal_factor(const Eigen::MatrixXd& modes, double heading_rad) {
  const double c = std::cos(heading_rad), s = std::sin(heading_rad);
  Eigen::VectorXcd f(modes.rows());
  for (Index i = 0; i < modes.rows(); ++i) f(i) = Complex(modes(i, 2), -(modes(i, 0) * c + modes(i, 1) * s));
  return f;
}

Eigen::MatrixXd generalised_normals(const Points& points, const Points& normals, const Vec3& reference) {
  Eigen::MatrixXd modes(points.rows(), 6);
  for (Index i = 0; i < points.rows(); ++i) {
    const Vec3 n = normals.row(i).transpose();
    const Vec3 r = points.row(i).transpose() - reference;
    modes.block<1, 3>(i, 0) = n.transpose();
    modes.block<1, 3>(i, 3) = r.cross(n).transpose();
  }
  return modes;
}

}  // namespace

double packet_spectrum(double omega, double peak_frequency) {
  const double nu = omega / peak_frequency;
  return nu * nu * std::exp(1.0 - nu * nu);
}

double WavePacket::elevation(double t) const {
  double eta = 0.0;
  for (std::size_t n = 0; n < omega.size(); ++n) eta += amplitude[n] * std::cos(omega[n] * (t - focus_time));
  return eta;
}

WavePacket make_wave_packet(double peak_frequency, double focus_time, double heading_rad, double period, double g) {
  SEAKEEP_VERIFY(std::isfinite(peak_frequency) && peak_frequency > 0.0,
                 "wave packet: peak frequency {} rad/s must be positive", peak_frequency);
  SEAKEEP_VERIFY(std::isfinite(period) && period > 0.0, "wave packet: repeat period {} s must be positive", period);
  WavePacket p;
  p.peak_frequency = peak_frequency;
  p.focus_time = focus_time;
  p.heading = heading_rad;
  p.g = g;
  const double d_omega = 2.0 * pi / period;
  const int count = static_cast<int>(std::ceil(packet_top * peak_frequency / d_omega));
  for (int n = 1; n <= count; ++n) {
    const double w = n * d_omega;
    p.omega.push_back(w);
    p.amplitude.push_back(packet_spectrum(w, peak_frequency) * d_omega);
  }
  return p;
}

double packet_focus_time(const geometry::PanelMesh& wetted, double heading_deg, double peak_frequency, double g) {
  SEAKEEP_VERIFY(std::isfinite(peak_frequency) && peak_frequency > 0.0,
                 "wave packet: peak frequency {} rad/s must be positive", peak_frequency);
  const double beta = heading_deg * pi / 180.0;
  double reach = 0.0;  // largest |x'| on the hull
  for (Index v = 0; v < wetted.vertices.rows(); ++v) {
    reach = std::max(reach, std::abs(wetted.vertices(v, 0) * std::cos(beta) + wetted.vertices(v, 1) * std::sin(beta)));
  }
  return std::max(packet_half_width / peak_frequency, upstream_factor * reach * peak_frequency / g);
}

double packet_passage_end(double focus_time, double peak_frequency) {
  return focus_time + packet_half_width / peak_frequency;
}

DiffractionRecord diffraction_run(const geometry::PanelMesh& wetted, const DiffractionOptions& options) {
  SEAKEEP_VERIFY(std::isfinite(options.dt) && options.dt > 0.0, "diffraction: time step dt = {} s must be positive",
                 options.dt);
  SEAKEEP_VERIFY(std::isfinite(options.peak_frequency) && options.peak_frequency > 0.0,
                 "diffraction: packet peak frequency {} rad/s must be positive", options.peak_frequency);
  SEAKEEP_VERIFY(std::isfinite(options.heading_deg), "diffraction: heading {} deg must be finite", options.heading_deg);
  SEAKEEP_VERIFY(options.rho > 0.0 && options.g > 0.0, "diffraction: density {} and gravity {} must be positive",
                 options.rho, options.g);
  SEAKEEP_VERIFY(std::isfinite(options.focus_time) && options.focus_time >= 0.0,
                 "diffraction: focus time {} s must be positive (or 0 for automatic)", options.focus_time);
  const double wp = options.peak_frequency;
  const double beta = options.heading_deg * pi / 180.0;
  const double t0_needed = packet_focus_time(wetted, options.heading_deg, wp, options.g);
  const double t0 = options.focus_time > 0.0 ? options.focus_time : t0_needed;
  SEAKEEP_VERIFY(t0 >= 0.999 * t0_needed,
                 "diffraction: focus time {} s is too early: the packet (peak {} rad/s) would already be on the hull "
                 "at t = 0; use at least {:.4g} s (or 0 for automatic)",
                 t0, wp, t0_needed);
  const double end_needed = packet_passage_end(t0, wp);
  SEAKEEP_VERIFY(std::isfinite(options.duration) && options.duration >= end_needed,
                 "diffraction: duration {} s ends before the wave packet (focused at t0 = {:.4g} s) has passed; "
                 "use at least {:.4g} s plus the time the scattered waves take to leave (tens of sqrt(l/g))",
                 options.duration, t0, end_needed);
  SEAKEEP_VERIFY(packet_top * wp * options.dt <= pi,
                 "diffraction: time step {} s is too coarse for the packet: its components reach {:.4g} rad/s, which "
                 "needs dt <= {:.4g} s (below the Nyquist limit)",
                 options.dt, packet_top * wp, pi / (packet_top * wp));
  const int steps = static_cast<int>(std::lround(options.duration / options.dt));

  HistoryOptions history;
  history.dt = options.dt;
  history.steps = steps;
  history.g = options.g;
  history.memory_budget_bytes = options.memory_budget_bytes;
  history.lid = options.lid;
  history.near_quadrature = options.near_quadrature;
  // Checks (mesh, budget) before the table and the O(N²) assembly: a history on the same panels.
  BemPanels probe_panels = prepare_panels(wetted);
  add_interior_lid(probe_panels, options.lid);
  { const ConvolutionHistory probe(probe_panels, history); }
  std::unique_ptr<green::TransientKernelTable> table;
  if (options.allow_kernel_table && kernel_table_pays_off(probe_panels.source_count(), steps)) {
    table = std::make_unique<green::TransientKernelTable>();
    history.kernel_table = table.get();
  }
  TransientSolver solver(wetted, history);
  const BemPanels& panels = solver.panels();
  const Index n = panels.size();

  DiffractionRecord record;
  record.dt = options.dt;
  record.rho = options.rho;
  record.g = options.g;
  record.reference = options.reference;
  // The discrete packet repeats with this period: its images at t0 ± period stay clear of the run.
  record.packet = make_wave_packet(wp, t0, beta, 2.0 * (options.duration + t0), options.g);
  record.collocation = panels.collocation;
  record.modes = generalised_normals(panels.collocation, panels.normals, options.reference);
  record.areas = panels.areas;
  const WavePacket& packet = record.packet;
  const auto nw = static_cast<Index>(packet.omega.size());

  // −∂φ_I/∂n = −Re(Σ_n Q_n e^{iω_n(t − t0)}), Q_n = a_n (ig/ω_n) k_n (n_z − i n_h) e^{k z − i k x'}.
  Eigen::MatrixXcd q(n, nw);
  const Eigen::VectorXcd normal_factor = incident_normal_factor(record.modes, beta);
  for (Index c = 0; c < nw; ++c) {
    const double w = packet.omega[static_cast<std::size_t>(c)];
    const double k = w * w / options.g;
    q.col(c) = (packet.amplitude[static_cast<std::size_t>(c)] * I * options.g * k / w) *
               normal_factor.cwiseProduct(incident_factor(panels.collocation, k, beta));
  }
  const Eigen::MatrixXd weights = (record.modes.array().colwise() * panels.areas.array()).matrix();
  Eigen::VectorXcd phase(nw);
  for (int m = 0; m <= steps; ++m) {
    const double t = m * options.dt;
    for (Index c = 0; c < nw; ++c) phase(c) = std::exp(I * (packet.omega[static_cast<std::size_t>(c)] * (t - t0)));
    const Eigen::VectorXd vn = -(q * phase).real();
    const StepPotential phi = solver.step(vn);
    record.potential_moment.emplace_back(weights.transpose() * (phi.impulsive + phi.memory));
    record.elevation.push_back(packet.elevation(t));
    if (options.progress) options.progress("diffraction", static_cast<double>(m) / steps);
  }
  // F_D = ρ dΨ/dt, for users of the time series (the transform uses Ψ itself).
  const double h = options.dt;
  const auto& f = record.potential_moment;
  record.diffraction_force.resize(f.size());
  for (int m = 0; m <= steps; ++m) {
    const auto i = static_cast<std::size_t>(m);
    Vec6 d;
    if (m == 0) {
      d = (-3.0 * f[0] + 4.0 * f[1] - f[2]) / (2.0 * h);
    } else if (m == steps) {
      d = (3.0 * f[i] - 4.0 * f[i - 1] + f[i - 2]) / (2.0 * h);
    } else {
      d = (f[i + 1] - f[i - 1]) / (2.0 * h);
    }
    record.diffraction_force[i] = options.rho * d;
  }
  return record;
}

Vec6c froude_krylov(const Points& collocation, const Eigen::MatrixXd& modes, const Eigen::VectorXd& areas, double omega,
                    double heading_rad, double g, double rho) {
  const double k = omega * omega / g;
  const Eigen::VectorXcd e = incident_factor(collocation, k, heading_rad).cwiseProduct(areas.cast<Complex>());
  return -rho * g * (modes.cast<Complex>().transpose() * e);
}

ExcitationCoefficients excitation_from_diffraction(const DiffractionRecord& record, const std::vector<double>& omega,
                                                   double min_level) {
  ExcitationCoefficients out;
  out.heading_deg = record.packet.heading * 180.0 / pi;
  const int steps = static_cast<int>(record.elevation.size()) - 1;
  SEAKEEP_VERIFY(steps >= 2, "excitation: the diffraction record has {} steps", steps);
  const double T = steps * record.dt;
  for (double w : omega) {
    SEAKEEP_VERIFY(std::isfinite(w) && w > 0.0, "excitation: frequency {} rad/s must be positive", w);
    const double level = packet_spectrum(w, record.packet.peak_frequency);
    SEAKEEP_VERIFY(level >= min_level,
                   "excitation: ω = {} rad/s is outside the wave packet's band (amplitude {:.3g} of its peak at {} "
                   "rad/s; the packet covers about {:.4g} to {:.4g} rad/s at {} of its peak)",
                   w, level, record.packet.peak_frequency, 0.2 * record.packet.peak_frequency,
                   2.2 * record.packet.peak_frequency, 0.1);
    const auto wt = piecewise_linear_fourier_weights(w, record.dt, steps);
    Complex eta = 0.0;
    Vec6c psi = Vec6c::Zero();
    for (int m = 0; m <= steps; ++m) {
      const auto i = static_cast<std::size_t>(m);
      eta += wt[i] * record.elevation[i];
      psi += wt[i] * record.potential_moment[i].cast<Complex>();
    }
    // ∫0^T Ψ' e^{−iωt} dt = Ψ(T) e^{−iωT} − Ψ(0) + iω ∫0^T Ψ e^{−iωt} dt.
    const Vec6c force = record.rho * (I * w * psi + record.potential_moment.back().cast<Complex>() * std::exp(-I * (w * T)) -
                                      record.potential_moment.front().cast<Complex>());
    const Vec6c diffraction = force / eta;
    const Vec6c fk = froude_krylov(record.collocation, record.modes, record.areas, w, record.packet.heading, record.g,
                                   record.rho);
    out.omega.push_back(w);
    out.diffraction.push_back(diffraction);
    out.froude_krylov.push_back(fk);
    out.total.push_back(fk + diffraction);
    out.packet_level.push_back(level);
  }
  return out;
}

ExcitationCoefficients excitation_haskind(const RadiationIrf& irf, const std::vector<double>& omega, double heading_deg) {
  SEAKEEP_VERIFY(!irf.potential_memory.empty(),
                 "Haskind excitation: the impulse response was run without record_potentials");
  SEAKEEP_VERIFY(irf.speed == 0.0, "Haskind excitation: zero speed only (the run had U = {} m/s)", irf.speed);
  SEAKEEP_VERIFY(std::isfinite(heading_deg), "Haskind excitation: heading {} deg must be finite", heading_deg);
  ExcitationCoefficients out;
  out.heading_deg = heading_deg;
  out.modes = irf.modes;
  const double beta = heading_deg * pi / 180.0;
  const Eigen::MatrixXd modes = generalised_normals(irf.collocation, irf.normals, irf.reference);
  const Eigen::VectorXcd normal_factor = incident_normal_factor(modes, beta);
  for (double w : omega) {
    SEAKEEP_VERIFY(std::isfinite(w) && w > 0.0, "Haskind excitation: frequency {} rad/s must be positive", w);
    const double k = w * w / irf.g;
    const Eigen::MatrixXcd phi = radiation_potentials(irf, w);  // N × 6, per unit velocity
    const Eigen::VectorXcd e = incident_factor(irf.collocation, k, beta).cwiseProduct(irf.areas.cast<Complex>());
    const Vec6c fk = froude_krylov(irf.collocation, modes, irf.areas, w, beta, irf.g, irf.rho);
    // −iωρ ∬ φ_j ∂φ_I/∂n = −iωρ (ig/ω) k Σ φ_j (n_z − i n_h) e a = ρ g k Σ φ_j (n_z − i n_h) e a.
    Vec6c scattering = irf.rho * irf.g * k * (phi.transpose() * normal_factor.cwiseProduct(e));
    for (int j = 0; j < 6; ++j) {
      if (!irf.modes[static_cast<std::size_t>(j)]) scattering(j) = 0.0;
    }
    Vec6c total = fk + scattering;
    for (int j = 0; j < 6; ++j) {
      if (!irf.modes[static_cast<std::size_t>(j)]) total(j) = 0.0;
    }
    out.omega.push_back(w);
    out.froude_krylov.push_back(fk);
    out.diffraction.push_back(scattering);
    out.total.push_back(total);
    out.packet_level.push_back(1.0);
  }
  return out;
}

}  // namespace seakeep::bem
