// SPDX-License-Identifier: Apache-2.0
// Level 3, body nonlinear, through the whole simulation (Singh & Sen 2007 §2(c); METHOD.md §6, §9;
// issue 6): at vanishing steepness it agrees with level 1 in heave and pitch amplitude and phase
// (Wigley, λ/L 1.2, head seas), and in calm water a heave offset decays to the hydrostatic
// equilibrium. The cost per step by part is reported beside level 1's.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "level_comparison.hpp"

using namespace seakeep;
using test::compare_levels;
using test::RunSpec;

TEST_CASE("Level 3 agrees with level 1 at kA = 0.001 (Wigley, λ/L 1.2, head seas, Fn 0, 128 panels, T/24)",
          "[motion][level3][heavy]") {
  RunSpec spec;
  spec.steps_per_period = 24;
  spec.fk_subdivision = 2;
  compare_levels(spec, true);
}

TEST_CASE("Level 3 against level 1 at kA = 0.001, 128 panels, T/32: Fn 0 (measurement)", "[.][motion][level3]") {
  compare_levels(RunSpec{}, true);
}

TEST_CASE("Level 3 against level 1 at kA = 0.001, 128 panels, T/32: Fn 0.2 with and without the convective term (measurement)",
          "[.][motion][level3]") {
  // With the steady disturbance the levels differ (measured −22.1 % and 0.4° in heave, −3.4 % and
  // 3.2° in pitch; −9.7 %, 12.0° and +1.6 %, 0.6° without the convective term, as before 2026-12-22,
  // docs/validation.md "The convective term"): level 3 has the steady flow on the moving, re-meshed
  // hull and its interaction with the motion (−V·∇φ_s), level 1 superposes it on the mean hull
  // (Neumann–Kelvin).
  for (bool convective : {true, false}) {
    RunSpec spec;
    spec.froude = 0.2;
    spec.convective = convective;
    compare_levels(spec, false);
  }
}

TEST_CASE("Level 3 agrees with level 1 at kA = 0.001 and Fn 0.2 without the steady disturbance (m-terms kept)",
          "[.][motion][level3]") {
  // The uniform stream's m-terms: linearised U (θ n_z − ψ n_y) at level 1, U (n_x − n'_x) on the
  // rotated mesh at level 3 (about 40 s on 2 cores, hence hidden).
  RunSpec spec;
  spec.froude = 0.2;
  spec.steady = false;
  compare_levels(spec, true);
}

TEST_CASE("Level 3 in calm water: a heave offset decays to the hydrostatic equilibrium (Wigley, Fn 0)",
          "[motion][level3][heavy]") {
  motion::SimulationSetup s;
  s.hull = std::make_shared<geometry::WigleyHull>();
  s.level = forces::Level::body_nonlinear;
  s.wetted_mesh = {8, 3};
  s.fk_mesh = {12, 6};
  s.fk_subdivision = 2;
  s.dt = 0.35;
  s.duration = 20.0;
  s.initial_displacement[2] = 0.3;
  const motion::SimulationResult r = motion::simulate(s);
  // Peaks of |ξ3| per half period must fall, and the end lies near the equilibrium ξ = 0.
  std::vector<double> peaks;
  double current = 0.0;
  for (std::size_t i = 1; i < r.samples.size(); ++i) {
    const double z = r.samples[i].displacement[2];
    if (z * r.samples[i - 1].displacement[2] < 0.0) {
      peaks.push_back(current);
      current = 0.0;
    }
    current = std::max(current, std::abs(z));
  }
  REQUIRE(peaks.size() >= 4);
  INFO("heave peaks " << peaks[0] << ", " << peaks[1] << ", " << peaks[2] << ", " << peaks[3] << " m; at the end "
                      << r.samples.back().displacement[2] << " m");
  for (std::size_t i = 1; i < peaks.size(); ++i) CHECK(peaks[i] < peaks[i - 1]);
  CHECK(std::abs(r.samples.back().displacement[2]) < 0.1 * 0.3);
}
