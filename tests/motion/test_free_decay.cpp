// SPDX-License-Identifier: Apache-2.0
// Heave free decay of a floating hemisphere at zero speed (level 1, calm water): the damped natural
// period and the decay against the prediction from A33(ω_n), B33(ω_n) of the radiation impulse
// response on the same mesh and C33 (METHOD.md §5; the Cummins equation).
#include <catch2/catch.hpp>

#include <cmath>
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
  double period = 0.0;  ///< mean damped period from zero up-crossings and down-crossings [s]
  double zeta = 0.0;    ///< damping ratio from the logarithmic decrement of successive extremes
};

Decay measure(const std::vector<motion::TimeSample>& samples, int dof) {
  const auto [crossings, extremes] = motion::test::crossings_and_extremes(samples, dof);
  Decay d;
  REQUIRE(crossings.size() >= 5);
  REQUIRE(extremes.size() >= 4);
  // Skip the first half cycle (the start-up of the memory); 2 crossings per period.
  d.period = 2.0 * (crossings[4] - crossings[0]) / 4.0;
  // Decrement over one period (two half cycles), extremes 1 → 3.
  const double delta = std::log(extremes[1] / extremes[3]);
  d.zeta = delta / std::sqrt(4.0 * pi * pi + delta * delta);
  return d;
}

}  // namespace

TEST_CASE("Hemisphere heave free decay: period within 2 % and decay within 10 % of A33, B33, C33", "[motion][decay][heavy]") {
  const double a = 1.0;
  const double g = default_gravity;
  const auto hull = std::make_shared<geometry::Hemisphere>(a);
  motion::SimulationSetup s;
  s.hull = hull;
  s.wetted_mesh = {12, 6};
  s.dt = 0.1 * std::sqrt(a / g);
  s.duration = 26.0 * std::sqrt(a / g);
  s.free_dofs = {false, false, true, false, false, false};
  s.initial_displacement[2] = 0.05 * a;
  const auto run = motion::simulate(s);
  const Decay measured = measure(run.samples, 2);

  // Prediction: ω_n² = C33 / (M + A33(ω_n)), iterated; ζ = B33 / (2 (M + A33) ω_n); damped period.
  bem::RadiationOptions ro;
  ro.dt = s.dt;
  ro.duration = 30.0 * std::sqrt(a / g);
  ro.modes = {false, false, true, false, false, false};
  ro.reference = run.info.mass_properties.cog;
  const auto irf = bem::radiation_irf(geometry::panelise_wetted(*hull, s.wetted_mesh), ro);
  const double m = run.info.mass_properties.mass;
  const double c33 = run.info.restoring(2, 2);
  double omega = std::sqrt(c33 / (m + irf.added_mass_infinite(2, 2)));
  double a33 = 0.0, b33 = 0.0;
  for (int it = 0; it < 30; ++it) {
    const auto fc = bem::frequency_coefficients(irf, {omega});
    a33 = fc.added_mass[0](2, 2);
    b33 = fc.damping[0](2, 2);
    omega = std::sqrt(c33 / (m + a33));
  }
  // The decay rate of the root ω_n + iδ of −ω²(M + A(ω)) + C − iωB(ω) = 0 to first order in B:
  // δ = B / (2 (M + A) + ω dA/dω). The hemisphere's A33 falls steeply near ka = 1 (Hulme 1982), so
  // the ω dA/dω term is not negligible (it raises ζ by about 12 % here over B / 2(M + A) ω_n).
  const double h = 1e-3 * omega;
  const auto fd = bem::frequency_coefficients(irf, {omega - h, omega + h});
  const double da_domega = (fd.added_mass[1](2, 2) - fd.added_mass[0](2, 2)) / (2.0 * h);
  const double zeta_naive = b33 / (2.0 * (m + a33) * omega);
  const double zeta = b33 / ((2.0 * (m + a33) + omega * da_domega) * omega);
  WARN("predicted ζ " << zeta << " (without the dA/dω term " << zeta_naive << ")");
  const double period = 2.0 * pi / (omega * std::sqrt(1.0 - zeta * zeta));
  INFO("ω_n √(a/g) = " << omega * std::sqrt(a / g) << ", A33/M " << a33 / m << ", ζ predicted " << zeta
                       << " measured " << measured.zeta << "; period predicted " << period << " s, measured "
                       << measured.period << " s");
  CHECK(std::abs(measured.period / period - 1.0) < 0.02);
  CHECK(std::abs(measured.zeta / zeta - 1.0) < 0.10);
  WARN("hemisphere heave decay, " << run.info.wetted_panels << " panels: period " << measured.period << " s vs "
       << period << " s predicted (" << 100.0 * (measured.period / period - 1.0) << " %), ζ " << measured.zeta
       << " vs " << zeta << " (" << 100.0 * (measured.zeta / zeta - 1.0) << " %)");
}
