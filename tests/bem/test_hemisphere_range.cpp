// SPDX-License-Identifier: Apache-2.0
// The floating hemisphere at zero speed over the whole range 0.1 ≤ ka ≤ 3.0 (the level-1 solver
// issue): heave and surge A(ω), B(ω) from one impulse-response run at 1024 panels, with the interior
// ring removed (bem/irregular_frequency.hpp), within 3 % of each curve's peak, and converging from
// 256 panels. References: Hulme (1982) heave; Hulme surge A11 over the range and B11 up to ka 1.4
// (the transcription stops there), WAMIT's B11 beyond (code-to-code, tests/data headers).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <seakeep/bem/irregular_frequency.hpp>
#include <seakeep/bem/radiation.hpp>
#include <seakeep/core/constants.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>

#include "hulme_reference.hpp"

using namespace seakeep;

namespace {

constexpr double g = 9.81;
constexpr double rho = 1025.0;
// Peaks of the reference curves over 0.1 ≤ ka ≤ 3 (Hulme 1982): A33 0.8627 (ka 0.1), B33 0.341
// (ka 0.4), A11 0.668 (ka 0.7), B11 0.406 (ka 1.4).
constexpr double peak_a33 = 0.8627, peak_b33 = 0.341, peak_a11 = 0.668, peak_b11 = 0.406;

struct Worst {
  double a33 = 0.0, b33 = 0.0, a11 = 0.0, b11 = 0.0;  // max |Δ| / peak over the range
};

/// One run, heave and surge forced; Δt √(g/a) = 0.15 (the surge damping is Δt-limited: measured
/// worst |ΔB11| 2.7, 2.9, 3.6, 4.9 % of the peak at Δt √(g/a) = 0.1, 0.15, 0.2, 0.25, 576 panels),
/// record 40 √(a/g), single-precision coefficients (1024 panels in double would exceed the 4 GiB
/// default budget; the error of single storage is 2.4e-7 of the run's maximum).
Worst hemisphere_errors(int n_azimuth, bool remove_rings) {
  const double a = 1.0;
  const auto mesh = geometry::panelise_wetted(geometry::Hemisphere(a), {n_azimuth, n_azimuth / 2});
  bem::RadiationOptions opt;
  opt.dt = 0.15 * std::sqrt(a / g);
  opt.duration = 40.0 * std::sqrt(a / g);
  opt.modes = {true, false, true, false, false, false};
  opt.storage = bem::CoefficientStorage::single_precision;
  auto irf = bem::radiation_irf(mesh, opt);
  if (remove_rings) {
    for (const auto& r : bem::remove_interior_rings(irf)) {
      WARN(mesh.panel_count() << " panels: K" << r.i + 1 << r.j + 1 << " late mode at ka " << r.omega * r.omega * a / g
                              << ", growth " << r.growth << " 1/s, amplitude " << r.amplitude << ", explained "
                              << r.explained << (r.removed ? ": removed" : ": kept"));
    }
  }
  const double mass = rho * 2.0 / 3.0 * pi * a * a * a;
  Worst w;
  // Heave against Hulme.
  for (const auto& row : bem::test::hulme()) {
    if (row.ka < 0.1 || row.ka > 3.0) continue;
    const double omega = std::sqrt(row.ka * g / a);
    const auto fc = bem::frequency_coefficients(irf, {omega});
    const double a33 = fc.added_mass[0](2, 2) / mass, b33 = fc.damping[0](2, 2) / (mass * omega);
    INFO(mesh.panel_count() << " panels, ka " << row.ka << ": A33 " << a33 << " (Hulme " << row.a33 << "), B33 " << b33
                            << " (" << row.b33 << ")");
    w.a33 = std::max(w.a33, std::abs(a33 - row.a33) / peak_a33);
    w.b33 = std::max(w.b33, std::abs(b33 - row.b33) / peak_b33);
  }
  // Surge: A11 against Hulme; B11 against Hulme to ka 1.4, against WAMIT beyond.
  std::vector<bem::test::SurgeRow> surge;
  for (const auto& row : bem::test::hulme_surge()) {
    if (row.ka >= 0.1 && row.ka <= 3.0) surge.push_back(row);
  }
  for (const auto& row : bem::test::wamit_surge()) {
    if (row.ka > 1.45 && row.ka <= 3.0) surge.push_back({row.ka, std::numeric_limits<double>::quiet_NaN(), row.b11});
  }
  REQUIRE(surge.size() >= 18);
  for (const auto& row : surge) {
    const double omega = std::sqrt(row.ka * g / a);
    const auto fc = bem::frequency_coefficients(irf, {omega});
    const double a11 = fc.added_mass[0](0, 0) / mass, b11 = fc.damping[0](0, 0) / (mass * omega);
    if (!std::isnan(row.a11)) w.a11 = std::max(w.a11, std::abs(a11 - row.a11) / peak_a11);
    if (!std::isnan(row.b11)) w.b11 = std::max(w.b11, std::abs(b11 - row.b11) / peak_b11);
  }
  WARN(mesh.panel_count() << " panels" << (remove_rings ? " (rings removed)" : "") << ": worst |dA33| "
                          << 100 * w.a33 << " %, |dB33| " << 100 * w.b33 << " %, |dA11| " << 100 * w.a11
                          << " %, |dB11| " << 100 * w.b11 << " % of the peaks over 0.1 <= ka <= 3");
  return w;
}

}  // namespace

TEST_CASE("Hemisphere heave and surge A, B within 3 % of the peaks over 0.1 <= ka <= 3.0 at 1024 panels, converging",
          "[bem][radiation][validation][irregular][heavy]") {
  const Worst coarse = hemisphere_errors(16, true);
  const Worst fine = hemisphere_errors(32, true);
  CHECK(fine.a33 < 0.03);
  CHECK(fine.b33 < 0.03);
  CHECK(fine.a11 < 0.03);
  CHECK(fine.b11 < 0.03);
  // Converging with panel count: the errors of the panel-limited curves shrink from 256 to 1024.
  CHECK(fine.a33 < coarse.a33);
  CHECK(fine.b33 < coarse.b33);
  CHECK(fine.a11 < coarse.a11);
}
