// SPDX-License-Identifier: Apache-2.0
// φ and ∂φ/∂z at field points (PanelPotential::field_potential, field_vertical_velocity): the vertical
// stencil, and the hull held at rest in a head wave, where levels 1 and 3 solve the same problem on the
// same mesh by two codes (the level-1 solver's field history, the level-3 solver's eq. 12 at the point).
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include <seakeep/core/error.hpp>
#include <seakeep/forces/body_nonlinear_force_model.hpp>
#include <seakeep/forces/force_model.hpp>
#include <seakeep/forces/potential_force_model.hpp>

#include "wigley_head_sea.hpp"

using namespace seakeep;

TEST_CASE("vertical_stencil and stencil_values: central inside the water, one-sided at z = 0", "[forces][field]") {
  Points p(2, 3);
  p << 1.0, 2.0, -1.0,  //
      3.0, 0.0, -2e-5;
  const double h = 1e-4;
  const Points s = forces::vertical_stencil(p, h);
  REQUIRE(s.rows() == 6);
  CHECK(s(2, 2) == -1.0 + h);
  CHECK(s(3, 2) == 0.0);  // the point above stops at the free surface
  CHECK(s(5, 2) == -2e-5 - h);
  CHECK((s.col(2).array() <= 0.0).all());
  // φ = 3 z² − 2 z + x: the central difference is exact for a quadratic; the one-sided one is
  // first order, off by 3 (h − z) at most.
  Eigen::VectorXd phi(6);
  for (Index i = 0; i < 6; ++i) phi[i] = 3.0 * s(i, 2) * s(i, 2) - 2.0 * s(i, 2) + s(i, 0);
  Eigen::VectorXd value, dz;
  forces::stencil_values(s, phi, value, dz);
  CHECK(value[0] == phi[0]);
  CHECK(dz[0] == Approx(6.0 * -1.0 - 2.0).epsilon(1e-9));
  const double exact = 6.0 * -2e-5 - 2.0;
  CHECK(std::abs(dz[1] - exact) <= 3.0 * (h + 2e-5));
  CHECK(std::abs(dz[1] - exact) > 0.0);
  CHECK_THROWS_AS(forces::vertical_stencil(p, 0.0), Error);
}

TEST_CASE("Field points: the hull at rest in a wave gives levels 1 and 3 the same φ and ∂φ/∂z off the hull",
          "[forces][field]") {
  constexpr double dt = 0.6;
  constexpr int steps = 8;
  forces::PotentialModelOptions o = forces_test::wigley_head_sea(0.0, steps, dt);
  // Beside the bow, a little off the hull, and one below the bottom amidships (m, ship frame).
  Points points(2, 3);
  points << 45.0, 3.0, -0.8,  //
      0.0, 0.0, -7.0;
  o.field_points = points;
  forces::PotentialForceModel level1(o);
  forces::BodyNonlinearModelOptions o3;
  o3.common = o;
  o3.common.level = forces::Level::body_nonlinear;
  o3.common.field_points = Points();
  o3.kernel = forces::KernelChoice::exact;
  o3.field_points = points;
  o3.field_normals = Points::Zero(2, 3);
  o3.field_normals.col(1).setOnes();
  forces::BodyNonlinearForceModel level3(o3);
  double worst_phi = 0.0, worst_dz = 0.0, scale_phi = 0.0, scale_dz = 0.0;
  for (int m = 0; m <= steps; ++m) {
    forces::BodyState rest;
    rest.t = m * dt;
    level1.accept(rest);
    level3.accept(rest);
    const forces::PanelPotential& a = *level1.panel_potential();
    const forces::PanelPotential& b = *level3.panel_potential();
    REQUIRE(a.field_potential.size() == 2);
    REQUIRE(b.field_vertical_velocity.size() == 2);
    worst_phi = std::max(worst_phi, (a.field_potential - b.field_potential).cwiseAbs().maxCoeff());
    worst_dz = std::max(worst_dz, (a.field_vertical_velocity - b.field_vertical_velocity).cwiseAbs().maxCoeff());
    scale_phi = std::max(scale_phi, a.field_potential.cwiseAbs().maxCoeff());
    scale_dz = std::max(scale_dz, a.field_vertical_velocity.cwiseAbs().maxCoeff());
  }
  INFO("phi: largest " << scale_phi << ", difference " << worst_phi << "; dphi/dz: largest " << scale_dz
                       << ", difference " << worst_dz);
  CHECK(scale_dz > 0.01);
  // Measured 2e-16 and 7e-14 of the largest values: the same numbers by two codes, to rounding.
  CHECK(worst_phi <= 1e-10 * scale_phi);
  CHECK(worst_dz <= 1e-10 * scale_dz);
}

TEST_CASE("Field points: a level-1 field point above z = 0 is a ParameterError naming it", "[forces][field]") {
  forces::PotentialModelOptions o = forces_test::wigley_head_sea(0.0, 4, 0.6);
  o.field_points = Points(1, 3);
  o.field_points << 50.0, 0.0, 0.3;
  CHECK_THROWS_WITH(forces::PotentialForceModel(o), Catch::Contains("field point 0 at (50, 0, 0.3) m"));
}
