// SPDX-License-Identifier: Apache-2.0
// TransientSolver::save_state / restore_state: a solver restored at step M into a fresh solver on the
// same mesh continues bit for bit as the original, for the blocked memory sum (double and single
// storage, M inside a block), the plain sum (block size 1) and at forward speed; a state of another
// mesh or Δt is refused.
#include <catch2/catch.hpp>

#include <random>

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
