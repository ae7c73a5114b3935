// SPDX-License-Identifier: Apache-2.0
// Heave and pitch free decay of the Wigley hull (Singh & Sen 2007 eq. (22)) at zero speed, level 1,
// calm water, one degree of freedom free at a time: the damped natural period and the decay
// against the prediction from A(ω_n), B(ω_n) of the radiation impulse response on the same mesh
// and the restoring coefficient C (METHOD.md §5; the Cummins equation), issue 5.
//
// Two predictions are computed. (1) The issue's, on the real axis: ω_n² = C / (M + A(ω_n)),
// ζ = B(ω_n) / (2 (M + A(ω_n)) ω_n), damped period 2π / (ω_n √(1 − ζ²)). It misses the period by
// 3 % on this hull (measured −3.0 % heave, −2.9 % pitch; ζ −4 % heave, +12 % pitch), because B(ω)
// falls steeply through ω_n (ω B'/B = −1.6 in heave, −1.1 in pitch): continued to the complex
// frequency of the decay, ω = ω_r + iδ, Z = A − iB/ω gains Re Z ≈ A + δ (B'/ω − B/ω²), which
// shortens the period by ≈ ζ² |ω B'/B| (1.7 % heave, 1.2 % pitch; δ = ζω). (2) The complex
// root of C − ω² (M + Z(ω)) = 0 with Z continued by its Taylor series to second order in iδ (the
// dA/dω term the hemisphere test adds is the first-order part of it): the checks use this one.
// Measured (128 panels, Δt ≈ T/40, 5 periods; ≈ 12 s CPU for both):
//   heave: period 5.273 s vs 5.335 s complex root (−1.15 %), 5.437 s real axis (−3.0 %);
//          ζ 0.1032 vs 0.1033 (−0.1 %), 0.1076 real axis (−4.1 %)
//   pitch: period 5.402 s vs 5.504 s complex root (−1.86 %), 5.565 s real axis (−2.9 %);
//          ζ 0.1138 vs 0.1085 (+4.8 %), 0.1019 real axis (+11.7 %)
// The decrement of single periods scatters (heave 0.092, 0.114; pitch 0.144, 0.083), so ζ is the
// mean over two periods.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <memory>
#include <vector>

#include <seakeep/bem/radiation.hpp>
#include <seakeep/core/constants.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>
#include <seakeep/motion/simulation.hpp>

#include "decay_reference.hpp"

using namespace seakeep;

namespace {

struct Decay {
  double period = 0.0;      ///< mean damped period from the zero crossings after the first half cycle [s]
  double zeta = 0.0;        ///< damping ratio from the mean logarithmic decrement over two periods
  double zeta_early = 0.0;  ///< the same from the first of those periods alone
  double zeta_late = 0.0;   ///< and from the second
};

Decay measure(const std::vector<motion::TimeSample>& samples, int dof) {
  const auto [crossings, extremes] = motion::test::crossings_and_extremes(samples, dof);
  Decay d;
  REQUIRE(crossings.size() >= 7);
  REQUIRE(extremes.size() >= 6);
  // Crossing 0 ends the first quarter cycle; skip it and the next half cycle (the start-up of the
  // memory): two crossings a period, crossings 1 → 5 span two periods.
  d.period = (crossings[5] - crossings[1]) / 2.0;
  // Decrement per period (two half cycles) from extreme 1 (extreme 0 is the first one after the
  // release, at about half a period): mean over extremes 1 → 5 (two periods), and each period alone.
  // The single-period values scatter (heave 0.092 / 0.114, pitch 0.144 / 0.083): the decay is not one
  // exponential over these cycles (the memory's start from rest and the non-pole part of the
  // response), so the check uses the two-period mean.
  const auto ratio = [](double delta) { return delta / std::sqrt(4.0 * pi * pi + delta * delta); };
  d.zeta = ratio(0.5 * std::log(extremes[1] / extremes[5]));
  d.zeta_early = ratio(std::log(extremes[1] / extremes[3]));
  d.zeta_late = ratio(std::log(extremes[3] / extremes[5]));
  return d;
}

struct Prediction {
  // The first-order prediction on the real axis:
  double omega = 0.0;       ///< ω_n of ω² = C / (M + A(ω)), iterated [rad/s]
  double added_mass = 0.0;  ///< A(ω_n)
  double damping = 0.0;     ///< B(ω_n)
  double zeta = 0.0;        ///< B / (2 (M + A) ω_n)
  double period = 0.0;      ///< damped period 2π / (ω_n √(1 − ζ²)) [s]
  // The complex root ω = ω_r + iδ of C − ω² (M + Z(ω)) = 0, Z = A − iB/ω (time factor e^{iωt}),
  // with Z continued off the real axis by its Taylor series to second order in iδ (Z', Z'' by
  // central differences of frequency_coefficients at ω_r):
  double root_period = 0.0;  ///< 2π / ω_r [s]
  double root_zeta = 0.0;    ///< δ / |ω| (what the logarithmic decrement measures)
  double slope_b = 0.0;      ///< ω_r B'(ω_r) / B(ω_r)
  double slope_a = 0.0;      ///< ω_r A'(ω_r) / (M + A(ω_r))
};

Prediction predict(const bem::RadiationIrf& irf, int dof, double mass, double restoring) {
  using cd = std::complex<double>;
  Prediction p;
  p.omega = std::sqrt(restoring / (mass + irf.added_mass_infinite(dof, dof)));
  for (int it = 0; it < 50; ++it) {
    const auto fc = bem::frequency_coefficients(irf, {p.omega});
    p.added_mass = fc.added_mass[0](dof, dof);
    p.damping = fc.damping[0](dof, dof);
    const double next = std::sqrt(restoring / (mass + p.added_mass));
    const bool done = std::abs(next - p.omega) < 1e-12 * p.omega;
    p.omega = next;
    if (done) break;
  }
  p.zeta = p.damping / (2.0 * (mass + p.added_mass) * p.omega);
  p.period = 2.0 * pi / (p.omega * std::sqrt(1.0 - p.zeta * p.zeta));

  cd omega(p.omega, p.zeta * p.omega);
  for (int it = 0; it < 100; ++it) {
    const double wr = omega.real(), h = 0.02 * wr;
    const auto fc = bem::frequency_coefficients(irf, {wr - h, wr, wr + h});
    cd z[3];
    for (int i = 0; i < 3; ++i) {
      z[i] = cd(fc.added_mass[i](dof, dof), -fc.damping[i](dof, dof) / fc.omega[i]);
    }
    const cd z1 = (z[2] - z[0]) / (2.0 * h);
    const cd z2 = (z[2] - 2.0 * z[1] + z[0]) / (h * h);
    const cd id(0.0, omega.imag());
    const cd zc = z[1] + id * z1 + 0.5 * id * id * z2;
    const cd next = std::sqrt(restoring / (mass + zc));
    const bool done = std::abs(next - omega) < 1e-12 * std::abs(omega);
    omega = next;
    p.slope_b = wr * (fc.damping[2](dof, dof) - fc.damping[0](dof, dof)) / (2.0 * h) / fc.damping[1](dof, dof);
    p.slope_a = wr * (fc.added_mass[2](dof, dof) - fc.added_mass[0](dof, dof)) / (2.0 * h) /
                (mass + fc.added_mass[1](dof, dof));
    if (done) break;
  }
  p.root_period = 2.0 * pi / omega.real();
  p.root_zeta = omega.imag() / std::abs(omega);
  return p;
}

}  // namespace

TEST_CASE("Wigley free decay at zero speed, heave and pitch: period within 2 % and decay within 10 % of A, B, C",
          "[motion][decay][wigley][heavy]") {
  const auto [dof, release] = GENERATE(table<int, double>({{2, 0.1}, {4, 0.004}}));  // heave 0.1 m, pitch 0.004 rad
  const char* name = dof == 2 ? "heave" : "pitch";
  const auto hull = std::make_shared<geometry::WigleyHull>();
  motion::SimulationSetup s;
  s.hull = hull;
  s.wetted_mesh = {16, 4};
  s.fk_mesh = {16, 8};
  s.free_dofs = {false, false, false, false, false, false};
  s.free_dofs[static_cast<std::size_t>(dof)] = true;
  s.initial_displacement[dof] = release;
  // Δt ≈ T/40 of the undamped period with A∞ (check_setup's ω_max, one free DOF), ~5 periods.
  s.dt = 0.01;
  s.duration = 1.0;
  const double t_inf = 2.0 * pi / motion::check_setup(s).omega_max;
  s.dt = t_inf / 40.0;
  s.duration = 5.0 * t_inf;
  const auto run = motion::simulate(s);
  const Decay measured = measure(run.samples, dof);

  bem::RadiationOptions ro;
  ro.dt = s.dt;
  ro.duration = s.duration;  // the memory the run itself can use
  ro.modes = {false, false, false, false, false, false};
  ro.modes[static_cast<std::size_t>(dof)] = true;
  ro.reference = run.info.mass_properties.cog;
  const auto irf = bem::radiation_irf(geometry::panelise_wetted(*hull, s.wetted_mesh), ro);
  const double m = run.info.mass_properties.matrix()(dof, dof);
  const double c = run.info.restoring(dof, dof);
  const Prediction p = predict(irf, dof, m, c);
  INFO(name << ", " << run.info.wetted_panels << " panels, dt " << s.dt << " s: ω_n " << p.omega << " rad/s, A/M "
            << p.added_mass / m << ", A∞/M " << irf.added_mass_infinite(dof, dof) / m << ", ω B'/B " << p.slope_b
            << ", ω A'/(M+A) " << p.slope_a << "; period measured " << measured.period << " s, predicted "
            << p.period << " s (real axis), " << p.root_period << " s (complex root); ζ measured " << measured.zeta
            << " (per period " << measured.zeta_early << ", " << measured.zeta_late << "), predicted " << p.zeta << " (real axis), "
            << p.root_zeta << " (complex root)");
  WARN("Wigley " << name << " decay: period " << measured.period << " s vs " << p.period << " s real-axis ("
                 << 100.0 * (measured.period / p.period - 1.0) << " %), " << p.root_period << " s complex root ("
                 << 100.0 * (measured.period / p.root_period - 1.0) << " %); ζ " << measured.zeta << " (per period "
                 << measured.zeta_early << ", " << measured.zeta_late << ") vs " << p.zeta << " real-axis (" << 100.0 * (measured.zeta / p.zeta - 1.0)
                 << " %), " << p.root_zeta << " complex root (" << 100.0 * (measured.zeta / p.root_zeta - 1.0)
                 << " %); ω B'/B " << p.slope_b << ", ω A'/(M+A) " << p.slope_a);
  CHECK(std::abs(measured.period / p.root_period - 1.0) < 0.02);
  CHECK(std::abs(measured.zeta / p.root_zeta - 1.0) < 0.10);
}
