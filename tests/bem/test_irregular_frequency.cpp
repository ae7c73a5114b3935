// SPDX-License-Identifier: Apache-2.0
// The first irregular frequency of the floating hemisphere in the time-domain source formulation:
// the interior sloshing mode rings in the heave impulse response and grows slowly; the cause is
// separated from the time stepping, and the interior lid (rankine_system.hpp, LidOptions) is shown
// to remove it, with its measured cost.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <seakeep/bem/irregular_frequency.hpp>
#include <seakeep/bem/radiation.hpp>
#include <seakeep/core/constants.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>
#include <seakeep/core/error.hpp>

using namespace seakeep;

namespace {

constexpr double g = 9.81;
constexpr double rho = 1025.0;

bem::RadiationIrf heave_irf(int n_azimuth, double dt_nd, double duration_nd, bool lid) {
  const auto mesh = geometry::panelise_wetted(geometry::Hemisphere(1.0), {n_azimuth, n_azimuth / 2});
  bem::RadiationOptions opt;
  opt.dt = dt_nd / std::sqrt(g);
  opt.duration = duration_nd / std::sqrt(g);
  opt.modes = {false, false, true, false, false, false};
  opt.lid.enabled = lid;
  return bem::radiation_irf(mesh, opt);
}

/// max |K33(t)| / K33(0) over t √(g/a) ∈ [t0, t1).
double window_amplitude(const bem::RadiationIrf& irf, double dt_nd, double t0, double t1) {
  double amp = 0.0;
  for (std::size_t i = 0; i < irf.kernel.size(); ++i) {
    const double t = static_cast<double>(i) * dt_nd;
    if (t >= t0 && t < t1) amp = std::max(amp, std::abs(irf.kernel[i](2, 2)));
  }
  return amp / irf.kernel[0](2, 2);
}

/// The ka = ω² a / g of the largest Fourier amplitude of K33 over [t0, t1), scanned in 0.01 steps.
double dominant_ka(const bem::RadiationIrf& irf, double dt_nd, double t0, double t1) {
  double best = 0.0, best_ka = 0.0;
  for (double ka = 1.0; ka < 15.0; ka += 0.01) {
    const double w = std::sqrt(ka);  // ω √(a/g)
    double c = 0.0, s = 0.0;
    for (std::size_t i = 0; i < irf.kernel.size(); ++i) {
      const double t = static_cast<double>(i) * dt_nd;
      if (t >= t0 && t < t1) {
        c += irf.kernel[i](2, 2) * std::cos(w * t);
        s += irf.kernel[i](2, 2) * std::sin(w * t);
      }
    }
    if (c * c + s * s > best) {
      best = c * c + s * s;
      best_ka = ka;
    }
  }
  return best_ka;
}

struct HulmeError {
  double a, b;  // |Δ| / peak (A33 peak 0.876, B33 peak 0.341)
};

/// Hulme (1982), tests/data/hulme1982_hemisphere_heave.csv, at ka = 2.0, 2.5, 3.0.
HulmeError hulme_error(const bem::RadiationIrf& irf, double ka) {
  struct Row { double ka, a33, b33; };
  constexpr Row rows[] = {{2.0, 0.3884, 0.1031}, {2.5, 0.3988, 0.0674}, {3.0, 0.4111, 0.0452}};
  const Row* r = nullptr;
  for (const Row& x : rows) if (std::abs(x.ka - ka) < 1e-9) r = &x;
  REQUIRE(r != nullptr);
  const double omega = std::sqrt(ka * g);
  const auto fc = bem::frequency_coefficients(irf, {omega});
  const double mass = rho * 2.0 / 3.0 * pi;
  const double a33 = fc.added_mass[0](2, 2) / mass;
  const double b33 = fc.damping[0](2, 2) / (mass * omega);
  return {std::abs(a33 - r->a33) / 0.876, std::abs(b33 - r->b33) / 0.341};
}

}  // namespace

TEST_CASE("Without a lid the heave impulse response rings at the interior eigenfrequency and grows, whatever the time step",
          "[bem][radiation][irregular][heavy]") {
  // 64 panels, record 80 √(a/g). The physical K33 has decayed below 0.5 % of K33(0) by t = 20;
  // what remains is the interior (irregular-frequency) mode near ka 2.69 on this mesh. Its growth
  // is the same for Δt √(g/a) = 0.2 and 0.14 (measured amplitude ratios [60,80) / [20,40) 1.111 and
  // 1.105; 1.094 at Δt = 0.1), so it is not the trapezoidal convolution; it is the spatially
  // discretised interior mode itself (a 3×3 near-pair quadrature of the memory coefficients makes
  // it grow faster: ratio 1.43, measured offline; amplitudes 0.085, 0.057, 0.020 K33(0) at 64, 144,
  // 576 panels, ring at ka 2.69, 2.61, 2.60).
  double ratio[2];
  int k = 0;
  for (double dt_nd : {0.2, 0.14}) {
    const auto irf = heave_irf(8, dt_nd, 80.0, false);
    const double early = window_amplitude(irf, dt_nd, 20.0, 40.0);
    const double late = window_amplitude(irf, dt_nd, 60.0, 80.0);
    const double ka = dominant_ka(irf, dt_nd, 20.0, 80.0);
    INFO("dt " << dt_nd << ": ring ka " << ka << ", amplitude " << early << " -> " << late);
    CHECK(ka > 2.6);
    CHECK(ka < 2.8);
    CHECK(early > 0.05);
    CHECK(late > 1.05 * early);  // growing
    ratio[k++] = late / early;
  }
  INFO("growth ratios " << ratio[0] << ", " << ratio[1]);
  CHECK(std::abs(ratio[0] - ratio[1]) < 0.03);
}

TEST_CASE("The interior lid removes the ring and its growth", "[bem][radiation][irregular][heavy]") {
  // 64 panels, as above (without the lid: 0.084 at [20,40), growing). Measured with the lid:
  // 0.028 at [20,40), 0.012 at [60,80), the mode of the layer above the lid (ka ≈ 4–6 here).
  const double dt_nd = 0.2;
  const auto irf = heave_irf(8, dt_nd, 80.0, true);
  const double early = window_amplitude(irf, dt_nd, 20.0, 40.0);
  const double late = window_amplitude(irf, dt_nd, 60.0, 80.0);
  INFO("lid: late amplitude " << early << " -> " << late << ", at ka " << dominant_ka(irf, dt_nd, 20.0, 80.0));
  CHECK(early < 0.035);
  CHECK(late <= early);
}

TEST_CASE("Near the irregular frequency (2 <= ka <= 3) the lid gives Hulme's A33, B33 within 3 % of the peaks",
          "[bem][radiation][irregular][validation][heavy]") {
  // 144 panels, Δt √(g/a) = 0.15, record 30 √(a/g), as the Hulme test of test_radiation.cpp,
  // where, without the lid, B33 at ka = 2.5 is off by 17.6 % of its peak (the ring at ka 2.61).
  // Measured with the lid: |ΔA33| 2.4, 2.1, 1.8 %, |ΔB33| 2.0, 1.9, 1.6 % at ka 2, 2.5, 3. The
  // lid's cost (rankine_system.hpp): B33 −6.7 % of the peak at ka = 0.2 on this mesh (−10 % on 576
  // panels), which is why it is not the default.
  const auto lid = heave_irf(12, 0.15, 30.0, true);
  for (double ka : {2.0, 2.5, 3.0}) {
    const HulmeError e = hulme_error(lid, ka);
    INFO("lid, ka " << ka << ": |ΔA33| " << 100 * e.a << " %, |ΔB33| " << 100 * e.b << " % of the peaks");
    CHECK(e.a < 0.03);
    CHECK(e.b < 0.03);
  }
}

TEST_CASE("The lid needs a waterline; its panels lie on the body's section", "[bem][irregular]") {
  // A submerged cube has no waterplane, hence no irregular frequency and no lid.
  Points v(8, 3);
  v << -1, -1, -3, 1, -1, -3, 1, 1, -3, -1, 1, -3, -1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1;
  geometry::PanelIndices f(6, 4);
  f << 0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4, 1, 2, 6, 5, 2, 3, 7, 6, 3, 0, 4, 7;
  bem::BemPanels cube = bem::prepare_panels(geometry::make_mesh(v, f, "cube"));
  bem::LidOptions on;
  on.enabled = true;
  CHECK_THROWS_WITH(bem::add_interior_lid(cube, on), Catch::Contains("no panel at the waterline"));
  // The hemisphere's lid: a disc at the requested depth inside the section of the flat-panel mesh.
  bem::BemPanels hemi = bem::prepare_panels(geometry::panelise_wetted(geometry::Hemisphere(1.0), {12, 6}));
  bem::add_interior_lid(hemi, on);
  REQUIRE(hemi.lid_size() > 0);
  const double depth = 0.75 * std::sin(pi / 12.0);  // 0.75 × the depth of the top panel row
  CHECK(hemi.lid_depth == Approx(depth).epsilon(1e-9));
  double radius = 0.0;
  for (Index i = 0; i < hemi.lid_size(); ++i) {
    CHECK(hemi.lid_collocation(i, 2) == Approx(-depth).epsilon(1e-12));
    radius = std::max(radius, std::hypot(hemi.lid_collocation(i, 0), hemi.lid_collocation(i, 1)));
  }
  CHECK(radius < std::sqrt(1.0 - depth * depth));
  // The section of the flat-panel mesh is the regular 24-gon whose corners lie on the meridian
  // edges, 3/4 of the way from the waterline ring (radius 1) to the next (radius cos 15°); the lid
  // rings tile it exactly.
  const double corner_radius = 1.0 - 0.75 * (1.0 - std::cos(pi / 12.0));
  const double polygon_area = 12.0 * corner_radius * corner_radius * std::sin(pi / 12.0);
  CHECK(hemi.lid_areas.sum() == Approx(polygon_area).epsilon(1e-9));
}

TEST_CASE("Ring removal subtracts an undamped mode from a synthetic impulse response and leaves damped ones alone",
          "[bem][irregular]") {
  // K33 = a damped physical response + a ring (a slowly growing free mode, as the hemisphere's);
  // K53 = a damped oscillation alone, decaying by e^{-2} over the fit window; K13 = an algebraic tail.
  bem::RadiationIrf irf;
  irf.dt = 0.05;
  irf.modes = {false, false, true, false, false, false};
  const auto physical = [](double t) { return std::exp(-0.4 * t) * std::cos(1.3 * t); };
  const auto ring = [](double t) { return 0.02 * std::exp(0.004 * t) * std::cos(5.0 * t + 0.7); };
  for (int m = 0; m <= 800; ++m) {
    const double t = m * irf.dt;
    Mat6 k = Mat6::Zero();
    k(2, 2) = physical(t) + ring(t);
    k(4, 2) = 0.3 * std::exp(-0.1 * t) * std::cos(3.0 * t);
    k(0, 2) = 0.2 / ((1.0 + t) * (1.0 + t));
    irf.kernel.push_back(k);
  }
  const bem::RadiationIrf before = irf;
  const auto found = bem::remove_interior_rings(irf);
  REQUIRE(found.size() == 3);
  double recovered = 0.0;
  for (std::size_t m = 0; m < irf.kernel.size(); ++m) {
    recovered = std::max(recovered, std::abs(irf.kernel[m](2, 2) - physical(static_cast<double>(m) * irf.dt)));
    CHECK(irf.kernel[m](4, 2) == before.kernel[m](4, 2));
    CHECK(irf.kernel[m](0, 2) == before.kernel[m](0, 2));
  }
  for (const auto& r : found) {
    INFO("K" << r.i + 1 << r.j + 1 << ": omega " << r.omega << ", growth " << r.growth << ", explained " << r.explained);
    if (r.i == 2) {
      CHECK(r.removed);
      CHECK(r.omega == Approx(5.0).epsilon(1e-4));
      CHECK(r.growth == Approx(0.004).margin(2e-4));
      CHECK(r.amplitude == Approx(0.02 / before.kernel[0](2, 2)).epsilon(0.01));
    } else {
      CHECK_FALSE(r.removed);
    }
  }
  // The physical part is recovered to 1 % of the ring's amplitude (its own tail in the window,
  // e^{-8} at the window's start, is what the fit cannot separate).
  INFO("max |K33 - physical| after removal: " << recovered);
  CHECK(recovered < 2e-4);
}

TEST_CASE("Ring removal finds the hemisphere's interior mode in K33 and restores A33, B33 near ka = 2.5",
          "[bem][radiation][irregular][validation][heavy]") {
  // 144 panels, record 40 √(a/g) (the fit window [20, 40]: on a 30 record the window [15, 30] still
  // holds some of the physical response; measured B33 at ka 2.5 then 3.1 % off after removal):
  // without treatment B33 at ka 2.5 is off by 17.6 % of its peak.
  auto irf = heave_irf(12, 0.15, 40.0, false);
  const HulmeError raw = hulme_error(irf, 2.5);
  const auto found = bem::remove_interior_rings(irf);
  const auto heave = std::find_if(found.begin(), found.end(), [](const bem::InteriorRing& x) { return x.i == 2 && x.j == 2; });
  REQUIRE(heave != found.end());
  const auto& r = *heave;
  for (const auto& x : found) {
    if (x.i != 2) CHECK_FALSE(x.removed);
  }
  const double ka = r.omega * r.omega / g;  // a = 1 m
  INFO("ring in K33 at ka " << ka << ", growth " << r.growth << " 1/s, amplitude " << r.amplitude << " K33(0), explained " << r.explained);
  CHECK(r.removed);
  CHECK(ka > 2.55);
  CHECK(ka < 2.7);
  // Undamped within the fit's resolution: over the window [20, 40] √(a/g) the amplitude changes
  // by less than 10 % (the slow growth measured over 80 √(a/g) above is below what 20 resolve).
  CHECK(r.growth * 20.0 / std::sqrt(g) > -0.1);
  CHECK(raw.b > 0.10);
  for (double x : {2.0, 2.5, 3.0}) {
    const HulmeError e = hulme_error(irf, x);
    INFO("ring removed, ka " << x << ": |dA33| " << 100 * e.a << " %, |dB33| " << 100 * e.b << " % of the peaks");
    CHECK(e.a < 0.03);
    CHECK(e.b < 0.03);
  }
}
