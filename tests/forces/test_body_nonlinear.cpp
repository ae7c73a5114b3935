// SPDX-License-Identifier: Apache-2.0
// Level 3, body nonlinear (Singh & Sen 2007 §2(c); METHOD.md §5–6): a hull held at its mean pose in
// a wave is re-panelised every step into the same mesh, and then level 3 must give level 1's
// hydrodynamic forces to rounding — its memory sum recomputed over the stored past surfaces, its
// ∂φ/∂t from φ carried to body-fixed points, its A∞ refreshed — at zero and forward speed; and its
// Froude–Krylov and hydrostatics are level 2's (the same code) at any pose.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <seakeep/forces/body_nonlinear_force_model.hpp>
#include <seakeep/forces/potential_force_model.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/hydrostatics.hpp>
#include <seakeep/waves/airy.hpp>

#include "../bem/level1_near_rule.hpp"
#include "wigley_head_sea.hpp"

using namespace seakeep;

namespace {

forces::PotentialModelOptions wigley_options(double speed, int steps, double dt) {
  return forces_test::wigley_head_sea(speed, steps, dt);
}

double scaled(const Vec6& a, const Vec6& b, double scale) { return (a - b).cwiseAbs().maxCoeff() / scale; }

}  // namespace

TEST_CASE("Level 3 with the hull held at its mean pose equals level 1 to rounding (Fn 0 and 0.2)", "[forces][level3][heavy]") {
  const int steps = 16;
  const double dt = 0.6;
  for (double speed : {0.0, 0.2 * std::sqrt(default_gravity * 100.0)}) {
    forces::PotentialModelOptions o1 = wigley_options(speed, steps, dt);
    o1.level = forces::Level::linear;
    forces::PotentialForceModel level1(o1);
    forces::BodyNonlinearModelOptions o3;
    o3.common = o1;
    o3.kernel = forces::KernelChoice::exact;  // level 1 uses the exact kernel below 5e6 evaluations
    test::use_level1_near_rule(o3);  // and this near-pair rule
    forces::BodyNonlinearForceModel level3(o3);
    CHECK((level3.impulsive_added_mass() - level1.impulsive_added_mass()).cwiseAbs().maxCoeff() <=
          1e-12 * level1.impulsive_added_mass().cwiseAbs().maxCoeff());
    double scale_memory = 0.0, scale_diffraction = 0.0, scale_speed = 0.0;
    double d_memory = 0.0, d_diffraction = 0.0, d_speed = 0.0;
    for (int m = 0; m <= steps; ++m) {
      forces::BodyState s;
      s.t = m * dt;
      level1.accept(s);
      level3.accept(s);
      for (double frac : {0.0, 0.5, 1.0}) {  // the integrator's stage times inside the step
        forces::BodyState stage = s;
        stage.t = (m + frac) * dt;
        const forces::ForceBreakdown a = level1.evaluate(stage);
        const forces::ForceBreakdown b = level3.evaluate(stage);
        scale_memory = std::max(scale_memory, a.memory.cwiseAbs().maxCoeff());
        scale_diffraction = std::max(scale_diffraction, a.diffraction_impulsive.cwiseAbs().maxCoeff());
        scale_speed = std::max(scale_speed, a.forward_speed.cwiseAbs().maxCoeff());
        d_memory = std::max(d_memory, (a.memory - b.memory).cwiseAbs().maxCoeff());
        d_diffraction = std::max(d_diffraction, (a.diffraction_impulsive - b.diffraction_impulsive).cwiseAbs().maxCoeff());
        d_speed = std::max(d_speed, (a.forward_speed - b.forward_speed).cwiseAbs().maxCoeff());
      }
      CHECK(scaled(level3.impulsive_added_mass().col(2), level1.impulsive_added_mass().col(2),
                   level1.impulsive_added_mass()(2, 2)) < 1e-12);
    }
    INFO("U = " << speed << " m/s: memory " << d_memory / scale_memory << ", diffraction "
                << d_diffraction / scale_diffraction << ", forward speed " << (speed != 0.0 ? d_speed / scale_speed : 0.0)
                << " of their largest values " << scale_memory << ", " << scale_diffraction << ", " << scale_speed << " N");
    CHECK(scale_memory > 0.0);
    CHECK(d_memory <= 1e-9 * scale_memory);
    CHECK(d_diffraction <= 1e-11 * scale_diffraction);
    if (speed != 0.0) CHECK(d_speed <= 1e-9 * scale_speed);
    // The memory sum really was recomputed over all past surfaces: Σ_M N² M evaluations (+ waterline).
    const auto profile = level3.profile();
    const auto n = static_cast<std::size_t>(level3.wetted_mesh().panel_count());
    CHECK(profile.kernel_evaluations >= n * n * static_cast<std::size_t>(steps * (steps + 1) / 2));
    CHECK(profile.dry_carried == 0);
    CHECK(level3.meshes().size() == static_cast<std::size_t>(steps + 1));
  }
}

TEST_CASE("Level 3 Froude-Krylov and hydrostatics are level 2's at any pose", "[forces][level3]") {
  forces::PotentialModelOptions o2 = wigley_options(0.0, 4, 0.35);
  o2.level = forces::Level::froude_krylov;
  forces::PotentialForceModel level2(o2);
  forces::BodyNonlinearModelOptions o3;
  o3.common = o2;
  forces::BodyNonlinearForceModel level3(o3);
  CHECK(level3.rest_residual() == level2.rest_residual());
  forces::BodyState s;
  s.displacement[2] = 0.4;
  s.displacement[4] = 0.02;
  level2.accept(forces::BodyState{});
  level3.accept(s);  // level 3 meshes the accepted pose; the exact wrench is evaluated at s either way
  s.t = 0.1;
  const forces::ForceBreakdown a = level2.evaluate(s);
  const forces::ForceBreakdown b = level3.evaluate(s);
  CHECK(a.froude_krylov == b.froude_krylov);
  CHECK(a.hydrostatic == b.hydrostatic);
  // A∞ follows the pose: the sunk-by-0.4 m-less hull (heaved up) has a smaller heave added mass.
  CHECK(level3.impulsive_added_mass()(2, 2) < level2.impulsive_added_mass()(2, 2));
  CHECK(level3.wetted_mesh().vertices.col(2).maxCoeff() < 1e-9);
}

TEST_CASE("The factory builds levels 3 and 4", "[forces][level3][level4]") {
  forces::PotentialModelOptions o = wigley_options(0.0, 4, 0.35);
  o.level = forces::Level::body_nonlinear;
  const auto model = forces::make_force_model(o);
  CHECK(model->level() == forces::Level::body_nonlinear);
  o.level = forces::Level::body_exact;
  CHECK(forces::make_force_model(o)->level() == forces::Level::body_exact);
}

TEST_CASE("Level 4: the mapping turns normals no more than the wave slope, and beyond a bound the run stops with a diagnosis",
          "[forces][level4]") {
  // z → z − η_I(x) is a shear: a panel of normal n maps to one of normal ∝ (n_x + η_x n_z, n_y, n_z),
  // turned by at most atan|∇η_I| = atan(kA) (4.57° at kA 0.08) for panels small against λ. Mapping
  // alone cannot invert a panel below a non-breaking wave.
  forces::PotentialModelOptions o = wigley_options(0.0, 4, 0.35);
  forces::BodyNonlinearModelOptions o4;
  o4.common = o;
  o4.body_exact = true;
  {
    forces::BodyNonlinearForceModel level4(o4);
    CHECK(level4.level() == forces::Level::body_exact);
    level4.accept(forces::BodyState{});
    const forces::WettedMeshRecord& r = level4.meshes().back();
    INFO("largest normal turn " << r.mapping_max_turn_deg << "°, smallest area ratio " << r.mapping_min_area_ratio
                                << ", η_I over the hull " << r.elevation_min << " to " << r.elevation_max << " m");
    CHECK(r.mapping_max_turn_deg > 1.0);
    CHECK(r.mapping_max_turn_deg <= std::atan(0.08) * 180.0 / pi * 1.02);
    CHECK(r.mapping_min_area_ratio > 0.99);
    CHECK(r.elevation_max - r.elevation_min > 0.5);
    // The solved (mapped) mesh lies below z = 0; the original one reaches above it under the crest.
    CHECK(level4.solved_mesh().vertices.col(2).maxCoeff() < 1e-9);
    CHECK(level4.wetted_mesh().vertices.col(2).maxCoeff() > 0.1);
  }
  o4.mapping_max_turn_deg = 1.0;
  forces::BodyNonlinearForceModel strict(o4);
  try {
    strict.accept(forces::BodyState{});
    FAIL("no breakdown reported");
  } catch (const forces::BodyExactBreakdown& e) {
    INFO(e.what());
    CHECK(e.time() == 0.0);
    CHECK(e.step() == 0);
    CHECK(e.cause() == "mapping distortion");
    CHECK_FALSE(e.panels().empty());
    CHECK_THAT(e.what(), Catch::Contains("level 4 stopped at t = 0 s (step 0)") && Catch::Contains("panel "));
  }
  o4.mapping_max_turn_deg = 0.0;
  CHECK_THROWS_WITH(forces::BodyNonlinearForceModel(o4), Catch::Contains("mapping_max_turn_deg = 0 must lie in (0, 180]"));
}

TEST_CASE("Field points: φ at points fixed in the ship frame is the panels' φ at their centres (level 4: mapped by η_I)",
          "[forces][level3][level4]") {
  // The hull held at rest in the kA 0.08 head wave at Fn 0.2, the field points at the collocation
  // points of the last step's wetted mesh. At level 3 every step's mesh is the same one, so eq. (12)
  // at the points gives the solver's panel φ to rounding at every step. At level 4 the mesh below η_I
  // changes with the wave and the points are those of the last step, mapped by z → z − η_I before the
  // evaluation: the mapped panel's centroid differs from the mapped centre by the map's curvature
  // across the panel only.
  const int steps = 6;
  const double dt = 0.5;
  forces::PotentialModelOptions o = wigley_options(0.2 * std::sqrt(default_gravity * 100.0), steps, dt);
  for (const bool exact : {false, true}) {
    forces::BodyNonlinearModelOptions o3;
    o3.common = o;
    o3.body_exact = exact;
    {
      forces::BodyNonlinearForceModel probe(o3);
      for (int m = 0; m <= steps; ++m) {
        forces::BodyState s;
        s.t = m * dt;
        probe.accept(s);
      }
      o3.field_points = *probe.panel_potential()->collocation;
      o3.field_normals = *probe.panel_potential()->normals;
    }
    forces::BodyNonlinearForceModel model(o3);
    double worst = 0.0, scale = 0.0;
    for (int m = 0; m <= steps; ++m) {
      forces::BodyState s;
      s.t = m * dt;
      model.accept(s);
      const forces::PanelPotential& p = *model.panel_potential();
      REQUIRE(p.field_potential.size() == o3.field_points.rows());
      if (exact && m < steps) continue;  // level 4: the points are the last step's panels
      REQUIRE(p.potential.size() == o3.field_points.rows());
      worst = std::max(worst, (p.field_potential - p.potential).cwiseAbs().maxCoeff());
      scale = std::max(scale, p.potential.cwiseAbs().maxCoeff());
    }
    INFO((exact ? "level 4" : "level 3") << ": largest |φ(field point) − φ(panel)| " << worst << " of " << scale);
    CHECK(worst <= (exact ? 1e-2 : 1e-10) * scale);  // level 4: measured 4.2e-3
    CHECK(scale > 0.0);
  }
  // Level 4: points above the incident surface (here 5 and 10 m above z = 0, over crests of 0.9 m) are
  // taken on the free surface below them, z = 0 of the mapped frame, so both give the same φ (without
  // the rule eq. (12) above z = 0 gives two other values).
  forces::BodyNonlinearModelOptions o4;
  o4.common = o;
  o4.body_exact = true;
  o4.field_points.resize(2, 3);
  o4.field_points << 45.0, 1.0, 5.0, 45.0, 1.0, 10.0;
  o4.field_normals = Points::Zero(2, 3);
  o4.field_normals.col(1).setOnes();
  forces::BodyNonlinearForceModel above(o4);
  for (int m = 0; m <= steps; ++m) {
    forces::BodyState s;
    s.t = m * dt;
    above.accept(s);
    const Eigen::VectorXd& f = above.panel_potential()->field_potential;
    CHECK(std::isfinite(f[0]));
    CHECK(f[0] == f[1]);
  }
}
