// SPDX-License-Identifier: Apache-2.0
// TransientSolver::save_state / restore_state: a solver restored at step M into a fresh solver on the
// same mesh continues bit for bit as the original, for the blocked memory sum (double and single
// storage, M inside a block), the plain sum (block size 1) and at forward speed; a state of another
// mesh or Δt is refused. BodyNonlinearSolver (levels 3–4) likewise over surfaces re-panelised at
// every step, at zero and forward speed and with the adaptive near-pair rule; other options are refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include <seakeep/bem/body_nonlinear_solver.hpp>
#include <seakeep/bem/transient_solver.hpp>
#include <seakeep/core/state_archive.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>

using namespace seakeep;

namespace {

bool same(const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return a.size() == b.size() && (a.array() == b.array()).all(); }

/// Runs `steps` steps of random normal velocities, saves at `save_at`, restores into a fresh solver
/// and returns the number of later steps whose potentials or strengths differ (0 expected).
int mismatches(const geometry::PanelMesh& mesh, const bem::HistoryOptions& options, int steps, int save_at) {
  bem::TransientSolver original(mesh, options);
  std::mt19937 gen(42);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Eigen::VectorXd> vn(static_cast<std::size_t>(steps));
  for (auto& v : vn) {
    v.resize(original.panels().size());
    for (Index i = 0; i < v.size(); ++i) v[i] = normal(gen);
  }
  std::string state;
  std::vector<bem::StepPotential> reference;
  for (int m = 0; m < steps; ++m) {
    if (m == save_at) {
      StateWriter w;
      original.save_state(w);
      state = w.bytes();
    }
    reference.push_back(original.step(vn[static_cast<std::size_t>(m)]));
  }
  bem::TransientSolver restored(mesh, options);
  StateReader r(state, "test");
  restored.restore_state(r);
  CHECK(r.at_end());
  CHECK(restored.steps_taken() == save_at);
  int bad = 0;
  for (int m = save_at; m < steps; ++m) {
    const bem::StepPotential p = restored.step(vn[static_cast<std::size_t>(m)]);
    const bem::StepPotential& q = reference[static_cast<std::size_t>(m)];
    if (!same(p.memory, q.memory) || !same(p.impulsive, q.impulsive) || !same(p.sigma, q.sigma) ||
        !same(p.gradient_x, q.gradient_x)) {
      ++bad;
    }
  }
  return bad;
}

}  // namespace

TEST_CASE("TransientSolver checkpoint: restored at a step, it continues bit for bit", "[bem][checkpoint]") {
  const geometry::PanelMesh mesh = geometry::panelise_wetted(geometry::WigleyHull(), {6, 3});
  bem::HistoryOptions o;
  o.dt = 0.3;
  o.steps = 45;
  o.block_size = 8;
  CHECK(mismatches(mesh, o, 45, 13) == 0);  // inside the second block
  CHECK(mismatches(mesh, o, 45, 16) == 0);  // at a block boundary
  o.storage = bem::CoefficientStorage::single_precision;
  CHECK(mismatches(mesh, o, 45, 21) == 0);
  o.storage = bem::CoefficientStorage::double_precision;
  o.block_size = 1;  // the plain sum keeps every step's strengths
  CHECK(mismatches(mesh, o, 45, 30) == 0);
  o.block_size = 8;
  o.speed = 2.0;  // the C_x history at forward speed
  CHECK(mismatches(mesh, o, 45, 11) == 0);
}

TEST_CASE("TransientSolver checkpoint: a state of another mesh or time step is refused", "[bem][checkpoint]") {
  const geometry::PanelMesh mesh = geometry::panelise_wetted(geometry::WigleyHull(), {6, 3});
  bem::HistoryOptions o;
  o.dt = 0.3;
  o.steps = 20;
  bem::TransientSolver solver(mesh, o);
  (void)solver.step(Eigen::VectorXd::Ones(solver.panels().size()));
  StateWriter w;
  solver.save_state(w);
  {
    bem::TransientSolver finer(geometry::panelise_wetted(geometry::WigleyHull(), {8, 3}), o);
    StateReader r(w.bytes(), "test");
    CHECK_THROWS_WITH(finer.restore_state(r), Catch::Contains("BEM panels"));
  }
  {
    bem::HistoryOptions other = o;
    other.dt = 0.25;
    bem::TransientSolver slower(mesh, other);
    StateReader r(w.bytes(), "test");
    CHECK_THROWS_AS(slower.restore_state(r), CheckpointError);
  }
}

namespace {

bool same_step(const bem::StepPotential& p, const bem::StepPotential& q) {
  return same(p.memory, q.memory) && same(p.impulsive, q.impulsive) && same(p.sigma, q.sigma) &&
         same(p.gradient_x, q.gradient_x);
}

/// Level 3: the hull re-panelised below z = 0 at a heave and pitch that change every step (so every
/// past surface has its own geometry), random normal velocities; saved before step `save_at`,
/// restored into a fresh solver; returns the number of later steps that differ (0 expected).
int level3_mismatches(const bem::BodyNonlinearOptions& options, int save_at) {
  const geometry::WigleyHull hull;
  std::vector<geometry::PanelMesh> meshes;
  for (int m = 0; m < options.steps; ++m) {
    Vec6 xi = Vec6::Zero();
    xi[2] = 0.4 * std::sin(0.5 * m);
    xi[4] = 0.01 * std::cos(0.4 * m);
    meshes.push_back(geometry::panelise_below(hull, geometry::calm_water(), Pose::from_displacements(xi), {6, 3}));
  }
  bem::BodyNonlinearSolver original(options);
  original.set_reference_surface(geometry::panelise_wetted(hull, {6, 3}));  // used when reference_lag is set
  std::mt19937 gen(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Eigen::VectorXd> vn;
  std::string state;
  std::vector<bem::StepPotential> reference;
  for (int m = 0; m < options.steps; ++m) {
    if (m == save_at) {
      StateWriter w;
      original.save_state(w);
      state = w.bytes();
    }
    original.set_surface(meshes[static_cast<std::size_t>(m)]);
    Eigen::VectorXd v(original.panels().size());
    for (Index i = 0; i < v.size(); ++i) v[i] = normal(gen);
    vn.push_back(v);
    reference.push_back(original.step(v));
  }
  bem::BodyNonlinearSolver restored(options);
  restored.set_reference_surface(geometry::panelise_wetted(hull, {6, 3}));
  StateReader r(state, "test");
  restored.restore_state(r);
  CHECK(r.at_end());
  CHECK(restored.steps_taken() == save_at);
  CHECK(restored.kernel_evaluations() <= original.kernel_evaluations());
  int bad = 0;
  for (int m = save_at; m < options.steps; ++m) {
    restored.set_surface(meshes[static_cast<std::size_t>(m)]);
    if (!same_step(restored.step(vn[static_cast<std::size_t>(m)]), reference[static_cast<std::size_t>(m)])) ++bad;
  }
  CHECK(restored.kernel_evaluations() == original.kernel_evaluations());
  return bad;
}

}  // namespace

TEST_CASE("BodyNonlinearSolver checkpoint: restored at a step, it continues bit for bit over re-panelised surfaces",
          "[bem][checkpoint][level3]") {
  bem::BodyNonlinearOptions o;
  o.dt = 0.4;
  o.steps = 12;
  CHECK(level3_mismatches(o, 5) == 0);
  CHECK(level3_mismatches(o, 1) == 0);
  o.speed = 3.0;  // the past waterline segments of the line integral
  CHECK(level3_mismatches(o, 7) == 0);
  o.near_adaptive = true;  // the past panels' corners and radii
  CHECK(level3_mismatches(o, 4) == 0);
  o.far_history_lag = 1.2;  // the far-history coarsening: blocks of 3 from step 4 on
  o.far_history_stride = 3;
  CHECK(level3_mismatches(o, 9) == 0);
  o.reference_lag = 0.8;  // the reference far history: lumped strengths saved, its coefficients rebuilt on use
  CHECK(level3_mismatches(o, 6) == 0);
  o.far_history_lag = std::numeric_limits<double>::infinity();
  CHECK(level3_mismatches(o, 3) == 0);
}

TEST_CASE("BodyNonlinearSolver checkpoint: a state of other options is refused, naming the option", "[bem][checkpoint][level3]") {
  bem::BodyNonlinearOptions o;
  o.dt = 0.4;
  o.steps = 10;
  bem::BodyNonlinearSolver solver(o);
  solver.set_surface(geometry::panelise_wetted(geometry::WigleyHull(), {6, 3}));
  (void)solver.step(Eigen::VectorXd::Ones(solver.panels().size()));
  StateWriter w;
  solver.save_state(w);
  bem::BodyNonlinearOptions shorter = o;
  shorter.memory_length = 2.0;
  bem::BodyNonlinearSolver other(shorter);
  StateReader r(w.bytes(), "test");
  CHECK_THROWS_AS(other.restore_state(r), CheckpointError);
  StateReader r2(w.bytes(), "test");
  CHECK_THROWS_WITH(other.restore_state(r2), Catch::Contains("memory length"));
  bem::BodyNonlinearOptions coarsened = o;
  coarsened.far_history_lag = 2.0;
  bem::BodyNonlinearSolver other_far(coarsened);
  StateReader r4(w.bytes(), "test");
  CHECK_THROWS_WITH(other_far.restore_state(r4), Catch::Contains("far-history lag"));
  coarsened.far_history_lag = o.far_history_lag;
  coarsened.far_history_stride = 5;
  bem::BodyNonlinearSolver other_stride(coarsened);
  StateReader r5(w.bytes(), "test");
  CHECK_THROWS_WITH(other_stride.restore_state(r5), Catch::Contains("far-history stride"));
  bem::BodyNonlinearOptions referenced = o;
  referenced.reference_lag = 1.2;
  bem::BodyNonlinearSolver other_reference(referenced);
  other_reference.set_reference_surface(geometry::panelise_wetted(geometry::WigleyHull(), {6, 3}));
  StateReader r6(w.bytes(), "test");
  CHECK_THROWS_WITH(other_reference.restore_state(r6), Catch::Contains("reference far-history lag"));
  bem::BodyNonlinearOptions longer = o;
  longer.steps = 11;
  bem::BodyNonlinearSolver other_length(longer);
  StateReader r3(w.bytes(), "test");
  CHECK_THROWS_WITH(other_length.restore_state(r3), Catch::Contains("run length"));
}
