// SPDX-License-Identifier: Apache-2.0
// The 6×6 restoring matrix against finite differences of the exact (re-panelised) hydrostatic
// force and moment, and the free-floating equilibrium.
#include <catch2/catch.hpp>

#include <cmath>

#include <seakeep/core/constants.hpp>
#include <seakeep/core/error.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/hydrostatics.hpp>

using namespace seakeep;
using namespace seakeep::geometry;

namespace {

constexpr double rho = 1025.0;
constexpr double g = 9.81;

/// Buoyancy plus weight (force, moment about the origin) of the hull displaced by ξ, with the
/// centre of gravity `cog` (hull frame) moving with the body.
Vec6 hydrostatic_wrench(const HullSurface& hull, const Vec6& xi, double mass, const Vec3& cog,
                        const PanelisationOptions& opts) {
  const Pose pose = Pose::from_displacements(xi);
  const Hydrostatics h = compute_hydrostatics(panelise_below(hull, calm_water(), pose, opts));
  const Vec3 buoyancy(0.0, 0.0, rho * g * h.volume);
  const Vec3 weight(0.0, 0.0, -mass * g);
  const Vec3 g_earth = pose.apply(cog);
  Vec6 w;
  w.head<3>() = buoyancy + weight;
  w.tail<3>() = h.centre_of_buoyancy.cross(buoyancy) + g_earth.cross(weight);
  return w;
}

}  // namespace

TEST_CASE("Restoring matrix equals minus the derivative of the exact hydrostatic wrench", "[hydrostatics]") {
  // The derivative re-panelises the displaced hull, so it carries the O(h²) difference between
  // the heeled and upright meshes: measured 0.5 % of C44's buoyancy terms at 40 × 12, 0.12 % at
  // 80 × 24, 0.03 % at 160 × 48. The tolerance below is for 80 × 24.
  const WigleyHull hull;
  const PanelisationOptions opts{80, 24};
  const Hydrostatics h = compute_hydrostatics(panelise_wetted(hull, opts));
  const double mass = rho * h.volume;
  const Vec3 cog(h.centre_of_buoyancy.x(), 0.0, -1.0);  // KG = T − 1 m
  const Mat6 c = restoring_matrix(h, mass, cog, rho, g);
  CHECK((c - c.transpose()).cwiseAbs().maxCoeff() < 1e-6 * c.cwiseAbs().maxCoeff());
  CHECK(c(2, 2) == Approx(rho * g * h.waterplane_area).epsilon(1e-12));
  CHECK(c(3, 3) == Approx(rho * g * h.volume * gm_t(h, cog.z())).epsilon(1e-10));
  CHECK(c(4, 4) == Approx(rho * g * h.volume * gm_l(h, cog.z()) + rho * g * h.waterplane_area * std::pow(h.centre_of_flotation.x(), 2)).epsilon(1e-10));
  for (int j : {2, 3, 4}) {
    const double step = j == 2 ? 1e-3 : 1e-4;
    Vec6 xp = Vec6::Zero();
    Vec6 xm = Vec6::Zero();
    xp[j] = step;
    xm[j] = -step;
    const Vec6 derivative = (hydrostatic_wrench(hull, xp, mass, cog, opts) - hydrostatic_wrench(hull, xm, mass, cog, opts)) / (2 * step);
    for (int i : {2, 3, 4}) {
      INFO("C(" << i + 1 << "," << j + 1 << ") = " << c(i, j) << ", −dF/dξ = " << -derivative[i]);
      // Scale: the buoyancy terms ρg(∫y² dA + ∇|z_B|) of the diagonal (C44 itself is a small
      // difference of large terms for this KG).
      const double scale_i = i == 2 ? c(2, 2) : rho * g * (i == 3 ? h.waterplane_syy : h.waterplane_sxx) + rho * g * h.volume * std::abs(h.centre_of_buoyancy.z());
      const double scale_j = j == 2 ? c(2, 2) : rho * g * (j == 3 ? h.waterplane_syy : h.waterplane_sxx) + rho * g * h.volume * std::abs(h.centre_of_buoyancy.z());
      CHECK(std::abs(c(i, j) + derivative[i]) <= 2e-3 * std::sqrt(scale_i * scale_j));
    }
  }
}

TEST_CASE("Equilibrium: a shifted centre of gravity trims the hull until B is below G", "[hydrostatics][heavy]") {
  const WigleyHull hull;
  const PanelisationOptions opts{40, 12};
  const Hydrostatics h0 = compute_hydrostatics(panelise_wetted(hull, opts));
  // Same mass, centre of gravity 1 m forward of B and on the waterline: trims by the bow.
  const double mass = rho * h0.volume;
  const Vec3 cog(h0.centre_of_buoyancy.x() + 1.0, 0.0, 0.0);
  const Equilibrium eq = find_equilibrium(hull, mass, cog, opts, rho);
  CHECK(eq.trim > 0.0);  // bow down
  CHECK(eq.hydrostatics.volume == Approx(mass / rho).epsilon(1e-9));
  CHECK(eq.hydrostatics.centre_of_buoyancy.x() == Approx(eq.pose.apply(cog).x()).margin(1e-6));
  // Small-trim estimate from the restoring matrix: C55 θ − C35... ≈ m g Δx.
  const Mat6 c = restoring_matrix(h0, mass, cog, rho, g);
  const double linear_trim = mass * g * 1.0 / c(4, 4);
  CHECK(eq.trim == Approx(linear_trim).epsilon(0.03));
  // Heavier: sinks by ≈ Δm / (ρ A_WP).
  const Equilibrium heavy = find_equilibrium(hull, mass * 1.01, Vec3(h0.centre_of_buoyancy.x(), 0, 0), opts, rho);
  CHECK(-heavy.sinkage == Approx(0.01 * h0.volume / h0.waterplane_area).epsilon(0.01));
  CHECK(std::abs(heavy.trim) < 1e-3);
}

TEST_CASE("Equilibrium refuses a mass the hull cannot float", "[hydrostatics]") {
  const WigleyHull hull;
  try {
    find_equilibrium(hull, 1e8, Vec3::Zero(), {20, 6}, rho);
    FAIL("no error");
  } catch (const ParameterError& e) {
    CHECK_THAT(e.what(), Catch::Contains("exceeds the displacement to the deck"));
  }
}
