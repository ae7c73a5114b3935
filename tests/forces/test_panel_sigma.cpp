// SPDX-License-Identifier: Apache-2.0
// The source strength σ that the force models hand out in PanelPotential (the VTK "sigma" field) is
// the solver's: at the first step, where no memory enters, it solves the Rankine body condition
// A σ = v_n on the panels of the model's own mesh and gives back the model's φ = P σ, at all four
// levels; at later steps it equals the σ of a solver stepped on its own with the same body condition.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include <seakeep/bem/body_nonlinear_solver.hpp>
#include <seakeep/bem/rankine_system.hpp>
#include <seakeep/bem/transient_solver.hpp>
#include <seakeep/forces/body_nonlinear_force_model.hpp>
#include <seakeep/forces/potential_force_model.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/hydrostatics.hpp>
#include <seakeep/green/rankine.hpp>
#include <seakeep/waves/airy.hpp>

#include "wigley_head_sea.hpp"

using namespace seakeep;

namespace {

constexpr double dt = 0.6;
constexpr int steps = 8;

/// The Wigley hull, 8 × 3 panels a side, in a head regular wave of kA 0.08 at λ/L 1.2, held at rest.
forces::PotentialModelOptions wigley_options(forces::Level level) {
  forces::PotentialModelOptions o = forces_test::wigley_head_sea(0.0, steps, dt);
  o.level = level;
  return o;
}

std::unique_ptr<forces::ForceModel> make_model(forces::Level level) {
  const forces::PotentialModelOptions o = wigley_options(level);
  if (level == forces::Level::linear || level == forces::Level::froude_krylov) {
    return std::make_unique<forces::PotentialForceModel>(o);
  }
  forces::BodyNonlinearModelOptions o3;
  o3.common = o;
  o3.kernel = forces::KernelChoice::exact;
  o3.body_exact = level == forces::Level::body_exact;
  return std::make_unique<forces::BodyNonlinearForceModel>(o3);
}

/// The body condition of a hull at rest: v_n = −u_I(x, t)·n at the given points (zero speed).
Eigen::VectorXd rest_normal_velocity(const waves::IncidentWave& wave, const Points& points, const Points& normals, double t) {
  Eigen::VectorXd vn(points.rows());
  for (Index i = 0; i < points.rows(); ++i) {
    vn[i] = -wave.velocity(points.row(i).transpose(), t).dot(normals.row(i).transpose());
  }
  return vn;
}

double max_abs(const Eigen::VectorXd& v) { return v.cwiseAbs().maxCoeff(); }

}  // namespace

TEST_CASE("PanelPotential::sigma solves the body condition on the model's own mesh at every level",
          "[forces][sigma]") {
  for (const auto level : {forces::Level::linear, forces::Level::froude_krylov, forces::Level::body_nonlinear,
                           forces::Level::body_exact}) {
    INFO("level " << static_cast<int>(level));
    const std::unique_ptr<forces::ForceModel> model = make_model(level);
    forces::BodyState rest;
    model->accept(rest);
    const forces::PanelPotential* pp = model->panel_potential();
    REQUIRE(pp != nullptr);
    REQUIRE(pp->mesh != nullptr);
    REQUIRE(pp->collocation != nullptr);
    const Index n = pp->mesh->panel_count();
    REQUIRE(n == 48);
    REQUIRE(pp->sigma.size() == n);
    REQUIRE(pp->potential.size() == n);
    REQUIRE(pp->collocation->rows() == n);
    // The mesh is the one the values belong to: its panel centroids are the collocation points.
    for (Index i = 0; i < n; ++i) {
      Vec3 corners[4];
      const int count = pp->mesh->corner_count(i);
      for (int c = 0; c < count; ++c) corners[c] = pp->mesh->corner(i, c);
      CHECK((green::panel_centroid(corners, count) - pp->collocation->row(i).transpose()).norm() <= 1e-12);
    }
    // σ is solved on the mesh φ lives on: the mean or re-panelised one (levels 1–3), its map to z = 0
    // at level 4; v_n is taken on the original panels (pp's collocation points and normals).
    const geometry::PanelMesh& solved =
        level == forces::Level::body_exact ? dynamic_cast<const forces::BodyNonlinearForceModel&>(*model).solved_mesh()
                                           : *pp->mesh;
    const bem::BemPanels panels = bem::prepare_panels(solved);
    const bem::RankineSystem rankine = bem::assemble_rankine(panels);
    const forces::PotentialModelOptions o = wigley_options(level);
    const Eigen::VectorXd vn = rest_normal_velocity(*o.wave, *pp->collocation, *pp->normals, 0.0);
    REQUIRE(max_abs(vn) > 0.1);  // the wave is there at t = 0
    // At step 0 there is no memory: A σ = v_n and φ = P σ, to the rounding of an LU solve on 48
    // panels (1e-10 of the largest value).
    CHECK(max_abs(rankine.normal_derivative * pp->sigma - vn) <= 1e-10 * max_abs(vn));
    CHECK(max_abs(rankine.potential * pp->sigma - pp->potential) <= 1e-10 * max_abs(pp->potential));
    CHECK(max_abs(pp->sigma) > 0.0);
  }
}

TEST_CASE("PanelPotential::sigma at later steps is the source strength of the solver stepped on its own",
          "[forces][sigma]") {
  SECTION("level 1: bem::TransientSolver on the mean wetted mesh") {
    const forces::PotentialModelOptions o = wigley_options(forces::Level::linear);
    forces::PotentialForceModel model(o);
    bem::HistoryOptions history;
    history.dt = dt;
    history.steps = steps;
    history.g = o.g;
    bem::TransientSolver solver(model.wetted_mesh(), history);
    const bem::BemPanels& p = solver.panels();
    double worst = 0.0, scale = 0.0;
    for (int m = 0; m <= steps; ++m) {
      forces::BodyState s;
      s.t = m * dt;
      model.accept(s);
      const bem::StepPotential sp = solver.step(rest_normal_velocity(*o.wave, p.collocation, p.normals, s.t));
      scale = std::max(scale, max_abs(sp.sigma));
      worst = std::max(worst, max_abs(model.panel_potential()->sigma - sp.sigma));
    }
    INFO("largest |sigma| " << scale << ", largest difference " << worst);
    CHECK(scale > 0.1);
    CHECK(worst <= 1e-12 * scale);
  }
  SECTION("level 3: bem::BodyNonlinearSolver on the re-panelised mesh (the mean one at rest)") {
    const forces::PotentialModelOptions o = wigley_options(forces::Level::body_nonlinear);
    forces::BodyNonlinearModelOptions o3;
    o3.common = o;
    o3.kernel = forces::KernelChoice::exact;
    forces::BodyNonlinearForceModel model(o3);
    bem::BodyNonlinearOptions so;
    so.dt = dt;
    so.steps = steps;
    so.g = o.g;
    bem::BodyNonlinearSolver solver(so);
    double worst = 0.0, scale = 0.0;
    for (int m = 0; m <= steps; ++m) {
      forces::BodyState s;
      s.t = m * dt;
      model.accept(s);
      solver.set_surface(model.solved_mesh());
      const bem::BemPanels& p = solver.panels();
      const bem::StepPotential sp = solver.step(rest_normal_velocity(*o.wave, p.collocation, p.normals, s.t));
      REQUIRE(sp.sigma.size() == model.panel_potential()->sigma.size());
      scale = std::max(scale, max_abs(sp.sigma));
      worst = std::max(worst, max_abs(model.panel_potential()->sigma - sp.sigma));
    }
    INFO("largest |sigma| " << scale << ", largest difference " << worst);
    CHECK(scale > 0.1);
    CHECK(worst <= 1e-12 * scale);
  }
}
