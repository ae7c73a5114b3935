// SPDX-License-Identifier: Apache-2.0
// The time-loop watchdog's cases beyond the non-finite state and the motion bound (issue 8): a
// singular influence matrix (exit status 6: a duplicated panel, and a thin plate by the condition
// estimate), a wetted surface that vanishes or loses its waterline at level 2 (7), a Fenton wave that does not converge (8), and the status of every watchdog and
// limit error (docs/robustness.md, "Exit statuses").
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <seakeep/bem/rankine_system.hpp>
#include <seakeep/core/watchdog.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>
#include <seakeep/motion/simulation.hpp>

#include "cli_files.hpp"

namespace fs = std::filesystem;
using seakeep::cli_test::run_cli;
using seakeep::cli_test::slurp;
using namespace seakeep;

namespace {

fs::path scratch(const std::string& name) { return seakeep::cli_test::scratch("watchdog", name); }

/// The Wigley at level 2 in calm water, thrown up or down by an initial heave velocity.
motion::SimulationSetup thrown_hull(double heave_velocity) {
  motion::SimulationSetup s;
  s.hull = std::make_shared<geometry::WigleyHull>();
  s.level = forces::Level::froude_krylov;
  s.dt = 0.1;
  s.duration = 10.0;
  s.wetted_mesh = {12, 3};
  s.fk_mesh = {12, 6};
  s.fk_subdivision = 2;
  s.initial_velocity[2] = heave_velocity;
  return s;
}

}  // namespace

TEST_CASE("watchdog: a duplicated panel makes the influence matrix singular in effect, and the error names both panels",
          "[cli][watchdog]") {
  const geometry::PanelMesh wigley = geometry::panelise_wetted(geometry::WigleyHull(), {8, 2});
  const Index n = wigley.panel_count();
  geometry::PanelIndices panels(n + 1, 4);
  panels.topRows(n) = wigley.panels;
  panels.row(n) = wigley.panels.row(5);  // panel n is panel 5 again
  const geometry::PanelMesh doubled = geometry::make_mesh(wigley.vertices, panels, "wigley with a duplicate");
  const bem::BemPanels bem_panels = bem::prepare_panels(doubled);
  try {
    (void)bem::assemble_rankine(bem_panels);
    FAIL("a singular influence matrix was accepted");
  } catch (const SingularSystemError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(e.panel() == n);
    CHECK(what.find(fmt::format("panels 5 and {}", n)) != std::string::npos);
    CHECK(what.find("duplicated or overlapping") != std::string::npos);
    CHECK(what.find("remove the duplicate") != std::string::npos);
    CHECK(exit_status(e) == 6);
  }
  // A copy lifted 1e-8 m off the panel along its normal: the condition estimate does not see it
  // (0.35), the collocation check does.
  Points lifted(wigley.vertex_count() + 4, 3);
  lifted.topRows(wigley.vertex_count()) = wigley.vertices;
  geometry::PanelIndices overlapping = panels;
  for (int c = 0; c < 4; ++c) {
    const Index v = wigley.vertex_count() + c;
    const int corner = wigley.panels(5, c < wigley.corner_count(5) ? c : 0);
    lifted.row(v) = wigley.vertices.row(corner) + 1e-8 * wigley.normal(5).transpose();
    overlapping(n, c) = c < wigley.corner_count(5) ? static_cast<int>(v) : -1;
  }
  const bem::BemPanels near_copy = bem::prepare_panels(geometry::make_mesh(lifted, overlapping, "wigley, lifted copy"));
  CHECK_THROWS_AS(bem::assemble_rankine(near_copy), SingularSystemError);
  // The undoubled mesh is well conditioned: the check does not fire on a good mesh.
  const bem::RankineSystem good = bem::assemble_rankine(bem::prepare_panels(wigley));
  CHECK(good.rcond > 1e-4);
}

namespace {

/// A thin rectangular plate, −1 ≤ x ≤ 1, −½ ≤ y ≤ ½, its mid-plane at z = −1 and thickness `gap`:
/// the top face (normal up) in 8 × 4 panels, the bottom face (normal down) in 7 × 4, so that no
/// collocation point of one face lies over one of the other (the nearest pair is 0.018 m apart
/// horizontally, far beyond the duplicate check's 1e-6 of a panel's size).
geometry::PanelMesh thin_plate(double gap) {
  const int top_x = 8, bottom_x = 7, ny = 4;
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 4>> quads;
  auto face = [&](int nx, double z, bool up) {
    const int base = static_cast<int>(vertices.size());
    for (int j = 0; j <= ny; ++j) {
      for (int i = 0; i <= nx; ++i) vertices.emplace_back(-1.0 + 2.0 * i / nx, -0.5 + 1.0 * j / ny, z);
    }
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const int a = base + j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
        quads.push_back(up ? std::array<int, 4>{a, b, c, d} : std::array<int, 4>{a, d, c, b});
      }
    }
  };
  face(top_x, -1.0 + 0.5 * gap, true);
  face(bottom_x, -1.0 - 0.5 * gap, false);
  Points v(static_cast<Index>(vertices.size()), 3);
  for (std::size_t k = 0; k < vertices.size(); ++k) v.row(static_cast<Index>(k)) = vertices[k].transpose();
  geometry::PanelIndices p(static_cast<Index>(quads.size()), 4);
  for (std::size_t k = 0; k < quads.size(); ++k) {
    for (int c = 0; c < 4; ++c) p(static_cast<Index>(k), c) = quads[k][static_cast<std::size_t>(c)];
  }
  return geometry::make_mesh(v, p, fmt::format("thin plate, gap {:g} m", gap));
}

}  // namespace

TEST_CASE("watchdog: a thin plate makes the influence matrix singular by the condition estimate, and the error names "
          "the panel",
          "[cli][watchdog]") {
  // The source formulation cannot represent a body of zero thickness: σ = +1 on the top face and −1
  // on the bottom (a charged capacitor) has no normal velocity outside it, to O(gap / size) from
  // the edges. The reciprocal condition of A therefore falls with the gap, while no two collocation
  // points coincide: the condition estimate, not the duplicate check, must find it.
  const geometry::PanelMesh reference = thin_plate(1e-3);
  REQUIRE(reference.panel_count() == 60);
  for (Index i = 0; i < reference.panel_count(); ++i) {
    CHECK(reference.normal(i).z() == Approx(i < 32 ? 1.0 : -1.0));  // out of the body: up on top, down below
  }
  std::vector<double> rcond;
  for (const double gap : {1e-2, 1e-4, 1e-6}) {
    const bem::RankineSystem sys = bem::assemble_rankine(bem::prepare_panels(thin_plate(gap)));
    rcond.push_back(sys.rcond);
  }
  INFO("rcond at gaps 1e-2, 1e-4, 1e-6 m: " << rcond[0] << ", " << rcond[1] << ", " << rcond[2]);
  CHECK(rcond[2] > 1e-12);  // still solved
  // Each hundredfold thinner plate: an estimate at least a hundredfold and at most 10⁴-fold smaller
  // (measured: 467× and 253×, about gap^1.3).
  for (std::size_t k = 0; k + 1 < rcond.size(); ++k) {
    CHECK(rcond[k] / rcond[k + 1] > 1e2);
    CHECK(rcond[k] / rcond[k + 1] < 1e4);
  }
  // Thinner still, below the 1e-12 limit: refused with exit status 6 by the condition estimate, which
  // is then in proportion to the gap (0.162 gap/m from 1e-11 to 2e-13 m).
  std::vector<double> refused;
  for (const double gap : {3e-12, 3e-13}) {
    const bem::BemPanels panels = bem::prepare_panels(thin_plate(gap));
    try {
      (void)bem::assemble_rankine(panels);
      FAIL("the influence matrix of a plate " << gap << " m thin was accepted");
    } catch (const SingularSystemError& e) {
      const std::string what = e.what();
      INFO(what);
      CHECK(exit_status(e) == 6);
      CHECK(e.rcond() <= 1e-12);
      CHECK(e.rcond() > 0.0);
      refused.push_back(e.rcond());
      CHECK(what.find("singular or ill-conditioned") != std::string::npos);
      CHECK(what.find("the limit is 1e-12") != std::string::npos);
      CHECK(what.find("duplicated or overlapping") == std::string::npos);  // not the duplicate path
      // It names the source panel of the smallest pivot, one of the plate's, and its collocation point.
      REQUIRE(e.panel() >= 0);
      REQUIRE(e.panel() < panels.size());
      CHECK(what.find(fmt::format("hull panel {} (collocation point ({:.6g}, {:.6g}, {:.6g}) m)", e.panel(),
                                  panels.collocation(e.panel(), 0), panels.collocation(e.panel(), 1),
                                  panels.collocation(e.panel(), 2))) != std::string::npos);
    }
  }
  REQUIRE(refused.size() == 2);
  CHECK(refused[0] / refused[1] == Approx(10.0).epsilon(0.05));
}

TEST_CASE("watchdog: level 2, a hull thrown out of the water stops with the wetted surface vanished",
          "[cli][watchdog]") {
  std::vector<double> times;
  try {
    (void)motion::simulate(thrown_hull(20.0), [&](const motion::TimeSample& t) { times.push_back(t.t); });
    FAIL("the run went on with the hull out of the water");
  } catch (const WettedSurfaceError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(what.find("vanished") != std::string::npos);
    CHECK(what.find("out of the water") != std::string::npos);
    CHECK(what.find(fmt::format("step {}", e.step())) != std::string::npos);
    CHECK(e.step() >= 3);                     // it flew for a while: not refused up front
    CHECK(e.time() == Approx(0.1 * e.step()));
    REQUIRE(times.size() == static_cast<std::size_t>(e.step()));  // every step before it was emitted
    CHECK(times.back() == Approx(e.time() - 0.1));
    CHECK(exit_status(e) == 7);
  }
}

TEST_CASE("watchdog: level 2, a hull driven under water stops with the waterline lost", "[cli][watchdog]") {
  std::vector<double> times;
  try {
    (void)motion::simulate(thrown_hull(-20.0), [&](const motion::TimeSample& t) { times.push_back(t.t); });
    FAIL("the run went on with the hull under water");
  } catch (const WettedSurfaceError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(what.find("lost its waterline") != std::string::npos);
    CHECK(what.find("under water") != std::string::npos);
    CHECK(e.step() >= 2);
    REQUIRE(times.size() == static_cast<std::size_t>(e.step()));
    CHECK(exit_status(e) == 7);
  }
  // A moderate throw (2 m/s) stays afloat to the end: the watchdog does not fire on a sound run.
  motion::SimulationSetup mild = thrown_hull(-2.0);
  mild.duration = 2.0;
  CHECK(motion::simulate(mild).samples.size() == 21);
}

TEST_CASE("watchdog: seakeep run with a Fenton wave that does not converge exits with status 8", "[cli][watchdog]") {
  // λ = 1.2 L = 120 m, kA 0.44: H = 16.81 m, 99 % of the breaking limit (16.93 m); Newton's method
  // fails near 16.79 m with the 20 terms.
  const fs::path out2 = scratch("fenton2");
  const int failed = run_cli("fig06_wigley_fn020_wl12_ka008.toml",
                             {"wave.type=fenton", "hull.panels_length=12", "hull.panels_girth=3"}, out2,
                             "--set wave.steepness=0.44");
  const std::string err = slurp(out2 / "stderr.txt");
  INFO(err);
  CHECK(failed == 8);
  CHECK(err.find("did not converge") != std::string::npos);
  CHECK(err.find("Fourier terms") != std::string::npos);
  CHECK(err.find("lower wave") != std::string::npos);
  CHECK_FALSE(fs::exists(out2 / "run" / "timeseries.csv"));  // refused before the run wrote anything
  // The main job's wave (kA 0.08) as a Fenton wave runs.
  const fs::path out3 = scratch("fenton3");
  CHECK(run_cli("fig06_wigley_fn020_wl12_ka008.toml",
                {"wave.type=fenton", "hull.panels_length=12", "hull.panels_girth=3", "time.duration=8",
                 "output.transient=0"},
                out3) == 0);
  CHECK(fs::exists(out3 / "run" / "summary.json"));
}

TEST_CASE("watchdog: every stop and limit has its own exit status", "[cli][watchdog]") {
  CHECK(exit_status(DivergenceError(1.0, 10, "diverged")) == 4);
  CHECK(exit_status(SingularSystemError(1.0, 10, 3, 0.0, "singular")) == 6);
  CHECK(exit_status(WettedSurfaceError(1.0, 10, "dry")) == 7);
  CHECK(exit_status(WaveConvergenceError("wave")) == 8);
  CHECK(exit_status(ResourceError("memory")) == 9);
  CHECK(exit_status(ParameterError("bad")) == 2);
  CHECK(exit_status(ConvergenceError("equilibrium")) == 2);
  CHECK(exit_status(std::runtime_error("other")) == 3);
}
