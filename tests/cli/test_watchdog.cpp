// SPDX-License-Identifier: Apache-2.0
// The time-loop watchdog's cases beyond the non-finite state and the motion bound (issue 8): a
// singular influence matrix (exit status 6), a wetted surface that vanishes or loses its waterline
// at level 2 (7), a Fenton wave that does not converge (8), and the status of every watchdog and
// limit error (docs/robustness.md, "Exit statuses").
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <seakeep/bem/rankine_system.hpp>
#include <seakeep/core/watchdog.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>
#include <seakeep/motion/simulation.hpp>

#include "cli_files.hpp"

namespace fs = std::filesystem;
using seakeep::cli_test::slurp;
using namespace seakeep;

namespace {

const std::string source_dir = fs::path(SEAKEEP_DATA_DIR).parent_path().string();

fs::path scratch(const std::string& name) { return seakeep::cli_test::scratch("watchdog", name); }

/// `seakeep run` of examples/cases/<case_name> with overrides and extra options; the exit status.
int run_cli(const std::string& case_name, const std::vector<std::string>& overrides, const fs::path& out,
            const std::string& options = "") {
  std::string command = "OMP_NUM_THREADS=1 \"" + std::string(SEAKEEP_CLI_EXE) + "\" run \"" + source_dir +
                        "/examples/cases/" + case_name + "\" --quiet " + options;
  for (const auto& o : overrides) command += " --set " + o;
  command += " --out \"" + (out / "run").string() + "\" 2> \"" + (out / "stderr.txt").string() + "\"";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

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
