// SPDX-License-Identifier: Apache-2.0
// Wave excitation of the floating hemisphere at zero speed: Froude–Krylov against the exact
// surface integral, the time-domain diffraction run (transient wave packet) against the Haskind
// relation from the radiation impulse response, and the far-field energy relation for heave.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <complex>
#include <vector>

#include <seakeep/bem/excitation.hpp>
#include <seakeep/bem/radiation.hpp>
#include <seakeep/core/constants.hpp>
#include <seakeep/core/error.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>

#include "hulme_reference.hpp"

using namespace seakeep;

namespace {

constexpr double g = 9.81;
constexpr double rho = 1025.0;

using bem::test::HulmeRow;
using bem::test::hulme;

/// Exact Froude–Krylov heave force on the hemisphere r = a, z ≤ 0, per unit amplitude:
/// X3 = ρ g ∬ e^{kz} e^{−ikx} (−n_z) dS = ρ g ∫0^a 2π r J0(kr) e^{−k√(a² − r²)} dr (the x phase
/// averages to J0 over the azimuth), by composite Gauss–Legendre in s = √(a² − r²) (smooth).
double exact_fk_heave(double a, double k) {
  // r dr = −s ds: X3 = 2π ρ g ∫0^a s J0(k √(a² − s²)) e^{−ks} ds.
  static constexpr double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
  static constexpr double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665, 0.2369268850561891};
  const int cells = 200;
  double sum = 0.0;
  for (int c = 0; c < cells; ++c) {
    const double lo = a * c / cells, hi = a * (c + 1) / cells;
    for (int q = 0; q < 5; ++q) {
      const double s = 0.5 * (lo + hi) + 0.5 * (hi - lo) * x[q];
      sum += 0.5 * (hi - lo) * w[q] * s * std::cyl_bessel_j(0.0, k * std::sqrt(std::max(0.0, a * a - s * s))) * std::exp(-k * s);
    }
  }
  return 2.0 * pi * rho * g * sum;
}

/// The two independent paths to X(ω) for the hemisphere, on one 144-panel mesh: the diffraction
/// run (wave packet, heading 0) and the radiation impulse response of surge and heave with its
/// potentials recorded (Haskind), both at Δt √(g/a) = 0.25; records of 40 and 30 √(a/g).
/// (Δt √(g/a) = 0.2 changes the agreement below by less than 0.1 % of the peak.)
struct HemisphereExcitation {
  std::vector<double> ka;
  std::vector<double> omega;
  bem::ExcitationCoefficients diffraction;
  bem::ExcitationCoefficients haskind;
  bem::FrequencyCoefficients radiation;
  double seconds = 0.0;
};

HemisphereExcitation hemisphere_excitation(bool lid, double ka_max) {
  const double a = 1.0;
  const double tau = std::sqrt(a / g);
  const auto mesh = geometry::panelise_wetted(geometry::Hemisphere(a), {12, 6});
  const auto start = std::chrono::steady_clock::now();
  bem::DiffractionOptions dopt;
  dopt.dt = 0.25 * tau;
  dopt.peak_frequency = 0.75 / tau;  // packet ≥ 13 % of its peak over 0.1 ≤ ka ≤ 2.5
  dopt.duration = 40.0 * tau;        // t0 = 11.3 √(a/g); the packet has passed by 22.7
  dopt.heading_deg = 0.0;
  dopt.lid.enabled = lid;
  const bem::DiffractionRecord record = bem::diffraction_run(mesh, dopt);
  bem::RadiationOptions ropt;
  ropt.dt = 0.25 * tau;
  ropt.duration = 30.0 * tau;
  ropt.modes = {true, false, true, false, false, false};
  ropt.record_potentials = true;
  ropt.lid.enabled = lid;
  const bem::RadiationIrf irf = bem::radiation_irf(mesh, ropt);
  HemisphereExcitation out;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (int i = 1; 0.1 * i <= ka_max + 1e-9; ++i) {
    out.ka.push_back(0.1 * i);
    out.omega.push_back(std::sqrt(0.1 * i * g / a));
  }
  out.diffraction = bem::excitation_from_diffraction(record, out.omega);
  out.haskind = bem::excitation_haskind(irf, out.omega, 0.0);
  out.radiation = bem::frequency_coefficients(irf, out.omega);
  return out;
}

/// max_ω |X_diffraction − X_Haskind| / max_ω |X_Haskind| for mode j.
double haskind_disagreement(const HemisphereExcitation& h, int j) {
  double peak = 0.0;
  double worst = 0.0;
  for (std::size_t i = 0; i < h.omega.size(); ++i) peak = std::max(peak, std::abs(h.haskind.total[i](j)));
  for (std::size_t i = 0; i < h.omega.size(); ++i) {
    const double e = std::abs(h.diffraction.total[i](j) - h.haskind.total[i](j)) / peak;
    INFO("mode " << j + 1 << ", ka " << h.ka[i] << ": X diffraction " << h.diffraction.total[i](j) / (rho * g * pi)
                 << ", Haskind " << h.haskind.total[i](j) / (rho * g * pi) << " (ρgπa²), difference " << 100 * e
                 << " % of the peak");
    CHECK(e < 0.03);
    worst = std::max(worst, e);
  }
  return worst;
}

}  // namespace

TEST_CASE("Froude-Krylov heave of the hemisphere converges to the exact surface integral", "[bem][excitation]") {
  // One-point quadrature at the panel centroids of the exact incident pressure: the error is the
  // panel geometry (flat panels inside the sphere: the 12-gon waterplane alone is 4.5 % short of
  // the circle) and the centroid rule, second order in the panel size. Measured: worst relative
  // error at ka 2.5, where the force is smallest: 7.3 % (144 panels), 1.8 % (576); at ka ≤ 1
  // within 1.0 % and 0.26 %.
  const double a = 1.0;
  const geometry::Hemisphere body(a);
  double previous = 1.0;
  for (int n : {12, 24}) {
    const auto mesh = geometry::panelise_wetted(body, {n, n / 2});
    const auto panels = bem::prepare_panels(mesh);
    const Eigen::MatrixXd modes = bem::mode_normals(panels, Vec3::Zero());
    double worst = 0.0;
    for (double ka : {0.1, 0.5, 1.0, 1.5, 2.0, 2.5}) {
      const double w = std::sqrt(ka * g / a);
      const bem::Vec6c x = bem::froude_krylov(panels.collocation, modes, panels.areas, w, 0.0, g, rho);
      const double exact = exact_fk_heave(a, ka / a);
      worst = std::max(worst, std::abs(x(2) - exact) / exact);
      // Axisymmetry: heave is real (in phase with the crest at the origin), surge leads by 90°.
      CHECK(std::abs(x(2).imag()) < 1e-9 * std::abs(x(2)));
      CHECK(std::abs(x(0).real()) < 1e-9 * std::abs(x(2)));
    }
    INFO(n * n << " panels: worst FK heave error " << worst);
    CHECK(worst < 0.3 * previous);  // halving the panel size: second order would give 0.25
    previous = worst;
  }
  CHECK(previous < 0.025);
}

TEST_CASE("Recorded radiation potentials reproduce A(w) and B(w) of the impulse response", "[bem][excitation]") {
  // A_jk − i B_jk/ω = −ρ ∬ φ_k(ω) n_j dS with φ_k(ω) the transform of the recorded potentials,
  // against frequency_coefficients (the transform of K = −ρ dΦ/dt by central differences,
  // Φ_jk = ∬ χ_k n_j dS): ∫0^T Φ' e^{−iωt} dt = Φ(T) e^{−iωT} + iω ∫0^T Φ e^{−iωt} dt, so with the
  // end term added the two differ only by the O((ωΔt)²) difference error. (Without it they differ
  // by up to 2.5 %: the record's truncation, which both paths share in one form or the other.)
  // 64 panels, Δt √(g/a) = 0.1, 20 √(a/g). Measured: 0.39 % of √(A∞_jj A∞_kk), at the largest ω
  // where (ωΔt)²/6 = 0.33 %.
  const double a = 1.0;
  const double tau = std::sqrt(a / g);
  const auto mesh = geometry::panelise_wetted(geometry::Hemisphere(a), {8, 4});
  bem::RadiationOptions opt;
  opt.dt = 0.1 * tau;
  opt.duration = 20.0 * tau;
  opt.modes = {true, false, true, false, true, false};
  opt.record_potentials = true;
  const auto irf = bem::radiation_irf(mesh, opt);
  REQUIRE(irf.potential_memory.size() == 201u);
  std::vector<double> omega;
  for (double ka : {0.2, 0.5, 1.0, 1.5, 2.0}) omega.push_back(std::sqrt(ka * g / a));
  const auto fc = bem::frequency_coefficients(irf, omega);
  const Eigen::MatrixXd modes = bem::mode_normals(bem::prepare_panels(mesh), Vec3::Zero());
  double worst = 0.0;
  for (std::size_t f = 0; f < omega.size(); ++f) {
    const Eigen::MatrixXcd phi = bem::radiation_potentials(irf, omega[f]);
    const Eigen::MatrixXd weights = (modes.array().colwise() * irf.areas.array()).matrix();
    const Eigen::MatrixXd end = weights.transpose() * irf.potential_memory.back();  // Φ(T)
    const double t_end = opt.dt * static_cast<double>(irf.potential_memory.size() - 1);
    const std::complex<double> end_factor = std::exp(std::complex<double>(0.0, -omega[f] * t_end)) /
                                            std::complex<double>(0.0, omega[f]);
    const Eigen::MatrixXcd z = -rho * weights.transpose().cast<std::complex<double>>() * phi -
                               rho * end_factor * end.cast<std::complex<double>>();
    for (int j : {0, 2, 4}) {
      for (int k : {0, 2, 4}) {
        const double scale_a = std::sqrt(std::abs(irf.added_mass_infinite(j, j) * irf.added_mass_infinite(k, k)));
        const double ea = std::abs(z(j, k).real() - fc.added_mass[f](j, k)) / scale_a;
        const double eb = std::abs(-z(j, k).imag() * omega[f] - fc.damping[f](j, k)) / (omega[f] * scale_a);
        INFO("ω " << omega[f] << ", (" << j + 1 << "," << k + 1 << "): A " << z(j, k).real() << " vs " << fc.added_mass[f](j, k)
                  << ", B " << -z(j, k).imag() * omega[f] << " vs " << fc.damping[f](j, k));
        CHECK(ea < 0.006);
        CHECK(eb < 0.006);
        worst = std::max({worst, ea, eb});
      }
    }
  }
  WARN("potentials vs impulse-response coefficients: worst " << 100 * worst << " % of sqrt(A∞_jj A∞_kk)");
  // Unforced modes have zero columns.
  CHECK(irf.potential_infinite.col(1).norm() == 0.0);
}

TEST_CASE("Hemisphere excitation from diffraction agrees with Haskind over 0.1 <= ka <= 2.5 (interior lid)",
          "[bem][excitation][validation][heavy]") {
  // 3 % of the curve's peak, heave and surge, complex values (phase included). Both paths carry
  // the interior lid (rankine_system.hpp, LidOptions): without it the hemisphere's first irregular
  // frequency (ka ≈ 2.6 on 144 panels) rings in both runs, differently: measured without the lid,
  // heave agrees within 1.4 % up to ka 2.2 (test below) but by 2.3, 3.5, 4.5 % at ka 2.3, 2.4,
  // 2.5; surge within 0.7 % everywhere. Measured with the lid: heave 0.73 %, surge 0.83 %.
  const auto h = hemisphere_excitation(true, 2.5);
  const double heave = haskind_disagreement(h, 2);
  const double surge = haskind_disagreement(h, 0);
  WARN("hemisphere, 144 panels + lid: diffraction vs Haskind, worst heave " << 100 * heave << " %, surge "
                                                                              << 100 * surge << " % of the peak; runs "
                                                                              << h.seconds << " s");
  // Port–starboard symmetry at heading 0: no sway force, roll or yaw moment.
  for (std::size_t i = 0; i < h.omega.size(); ++i) {
    for (int j : {1, 3, 5}) CHECK(std::abs(h.diffraction.total[i](j)) < 1e-6 * std::abs(h.diffraction.total[i](0)));
  }
}

TEST_CASE("Hemisphere heave: diffraction agrees with Haskind up to ka 2.2, and B33 = w^3 |X3|^2 / (2 rho g^3)",
          "[bem][excitation][validation][heavy]") {
  // The far-field energy relation of an axisymmetric body in deep water (Newman 1977, Marine
  // Hydrodynamics, ch. 6:
  // B_jj = k/(8πρg c_g) ∫|X_j(β)|² dβ, c_g = g/2ω), with B33 from the radiation impulse response
  // and X3 from the diffraction run: two solutions that share only the mesh. Tolerance 6 % of
  // Hulme's B33 peak (0.341 ρω 2/3 πa³) over 0.1 ≤ ka ≤ 2.2, measured 4.9 % (ka 2.1): the
  // impulse-response B33 ripples about the smooth energy curve with the period 2π/T of its
  // 30 √(a/g) record, the leak of the interior mode's ring (test_irregular_frequency.cpp). The
  // energy-derived B33 itself against Hulme (1982): within 4 % of the peak at his ka ≤ 2.0
  // (measured 3.2 %, |X3| about 1.5 % low on 144 panels). Diffraction against Haskind without
  // the lid: heave 1.4 %, surge 0.4 % of the peak up to ka 2.2.
  const auto h = hemisphere_excitation(false, 2.2);
  const double heave = haskind_disagreement(h, 2);
  const double surge = haskind_disagreement(h, 0);
  const double b_peak = 0.341;
  double worst_irf = 0.0, worst_hulme = 0.0;
  for (std::size_t i = 0; i < h.omega.size(); ++i) {
    const double w = h.omega[i];
    const double scale = rho * w * 2.0 / 3.0 * pi;  // a = 1
    const double b_irf = h.radiation.damping[i](2, 2) / scale;
    const double b_energy = std::pow(w, 3) * std::norm(h.diffraction.total[i](2)) / (2.0 * rho * g * g * g) / scale;
    INFO("ka " << h.ka[i] << ": B33 impulse response " << b_irf << ", from |X3|² " << b_energy);
    CHECK(std::abs(b_irf - b_energy) < 0.06 * b_peak);
    worst_irf = std::max(worst_irf, std::abs(b_irf - b_energy) / b_peak);
  }
  for (const auto& row : hulme()) {
    if (row.ka < 0.1 || row.ka > 2.0) continue;
    const auto it = std::find_if(h.ka.begin(), h.ka.end(), [&](double k) { return std::abs(k - row.ka) < 1e-9; });
    REQUIRE(it != h.ka.end());
    const auto i = static_cast<std::size_t>(it - h.ka.begin());
    const double w = h.omega[i];
    const double b_energy = std::pow(w, 3) * std::norm(h.diffraction.total[i](2)) / (2.0 * rho * g * g * g) /
                            (rho * w * 2.0 / 3.0 * pi);
    INFO("ka " << row.ka << ": B33 from |X3|² " << b_energy << ", Hulme " << row.b33);
    CHECK(std::abs(b_energy - row.b33) < 0.04 * b_peak);
    worst_hulme = std::max(worst_hulme, std::abs(b_energy - row.b33) / b_peak);
  }
  WARN("hemisphere, 144 panels, no lid: diffraction vs Haskind up to ka 2.2, worst heave "
       << 100 * heave << " %, surge " << 100 * surge << " %; energy relation " << 100 * worst_irf
       << " % of the B33 peak; |X3|² against Hulme " << 100 * worst_hulme << " %; runs " << h.seconds << " s");
}

TEST_CASE("Diffraction input errors come before any work", "[bem][excitation]") {
  const auto mesh = geometry::panelise_wetted(geometry::Hemisphere(1.0), {8, 4});
  bem::DiffractionOptions opt;
  opt.dt = 0.05;
  opt.peak_frequency = 2.0;
  opt.duration = 20.0;
  SECTION("time step") {
    opt.dt = 0.0;
    CHECK_THROWS_WITH(bem::diffraction_run(mesh, opt), Catch::Contains("dt = 0 s must be positive"));
  }
  SECTION("time step too coarse for the packet") {
    opt.dt = 0.4;
    CHECK_THROWS_WITH(bem::diffraction_run(mesh, opt), Catch::Contains("too coarse for the packet"));
  }
  SECTION("packet") {
    opt.peak_frequency = -1.0;
    CHECK_THROWS_WITH(bem::diffraction_run(mesh, opt), Catch::Contains("peak frequency -1 rad/s"));
  }
  SECTION("record shorter than the packet's passage") {
    opt.duration = 3.0;
    CHECK_THROWS_WITH(bem::diffraction_run(mesh, opt), Catch::Contains("ends before the wave packet"));
  }
  SECTION("focus too early") {
    opt.focus_time = 1.0;
    CHECK_THROWS_WITH(bem::diffraction_run(mesh, opt), Catch::Contains("too early"));
  }
  SECTION("memory budget") {
    opt.memory_budget_bytes = 1 << 16;
    CHECK_THROWS_WITH(bem::diffraction_run(mesh, opt), Catch::Contains("over the budget"));
  }
  SECTION("mesh above the free surface") {
    CHECK_THROWS_WITH(bem::diffraction_run(geometry::panelise_to_deck(geometry::Hemisphere(1.0), {8, 4}), opt),
                      Catch::Contains("above the mean free surface"));
  }
  SECTION("frequency outside the packet") {
    opt.duration = 10.0;
    opt.dt = 0.1;
    const auto record = bem::diffraction_run(mesh, opt);
    CHECK_THROWS_WITH(bem::excitation_from_diffraction(record, {20.0}), Catch::Contains("outside the wave packet's band"));
  }
  SECTION("Haskind needs the recorded potentials") {
    bem::RadiationOptions r;
    r.dt = 0.1;
    r.duration = 0.5;
    const auto irf = bem::radiation_irf(mesh, r);
    CHECK_THROWS_WITH(bem::excitation_haskind(irf, {1.0}, 0.0), Catch::Contains("record_potentials"));
  }
}
