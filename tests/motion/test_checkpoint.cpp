// SPDX-License-Identifier: Apache-2.0
// Checkpoint and restart through motion::simulate (RunControl): a run stopped at a step drawn at
// random, then resumed from its checkpoint, gives every sample after the stop bit for bit as the
// uninterrupted run, at levels 1 and 2, in a regular and an irregular sea, at zero and forward
// speed; a state of another setup is refused; level 3 refuses checkpoints naming the levels.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

#include <seakeep/core/state_archive.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/motion/simulation.hpp>
#include <seakeep/waves/airy.hpp>
#include <seakeep/waves/irregular_sea.hpp>
#include <seakeep/waves/spectrum.hpp>

using namespace seakeep;

namespace {

motion::SimulationSetup small_setup(forces::Level level, bool irregular, double speed) {
  motion::SimulationSetup s;
  s.hull = std::make_shared<geometry::WigleyHull>();
  waves::LinearWaveOptions wo;
  wo.heading = pi;
  if (irregular) {
    const auto spectrum = waves::make_spectrum("ittc", {2.0, 8.0, 3.3});
    waves::IrregularSeaOptions sea;
    sea.components = 40;
    sea.seed = 7;
    sea.wave = wo;
    s.wave = std::make_shared<waves::IrregularSea>(*spectrum, sea);
  } else {
    s.wave = std::make_shared<waves::AiryWave>(waves::AiryWave::from_length(0.5, 120.0, 0.0, wo));
  }
  s.level = level;
  s.speed = speed;
  s.wetted_mesh = {8, 3};
  s.fk_mesh = {8, 6};
  s.fk_subdivision = 2;
  s.dt = 0.25;
  s.duration = 20.0;  // 80 steps: the memory sum's blocks of 32 steps are crossed twice
  return s;
}

bool same(const Vec6& a, const Vec6& b) { return (a.array() == b.array()).all(); }

/// Stops the run at `stop`, resumes it from the final checkpoint and checks every later sample
/// against the uninterrupted run bit for bit; returns the largest |difference| seen (0).
double interrupted_difference(const motion::SimulationSetup& setup, int stop) {
  const motion::SimulationResult full = motion::simulate(setup);
  std::string state;
  int saved_step = -1;
  motion::RunControl first;
  int steps_seen = 0;
  first.stop_requested = [&] { return ++steps_seen == stop; };
  first.on_checkpoint = [&](int step, double, const std::string& s) {
    saved_step = step;
    state = s;
  };
  const motion::SimulationResult head = motion::simulate(setup, {}, first);
  REQUIRE(head.interrupted);
  REQUIRE(saved_step == stop);
  REQUIRE(head.samples.size() == static_cast<std::size_t>(stop) + 1);

  motion::RunControl second;
  second.resume = &state;
  const motion::SimulationResult tail = motion::simulate(setup, {}, second);
  REQUIRE_FALSE(tail.interrupted);
  REQUIRE(tail.resumed_from_step == stop);
  REQUIRE(tail.samples.size() + static_cast<std::size_t>(stop) + 1 == full.samples.size());
  double worst = 0.0;
  int mismatches = 0;
  for (std::size_t k = 0; k < tail.samples.size(); ++k) {
    const motion::TimeSample& a = tail.samples[k];
    const motion::TimeSample& b = full.samples[k + static_cast<std::size_t>(stop) + 1];
    REQUIRE(a.t == b.t);
    worst = std::max({worst, (a.displacement - b.displacement).cwiseAbs().maxCoeff(),
                      (a.velocity - b.velocity).cwiseAbs().maxCoeff(),
                      (a.forces.total() - b.forces.total()).cwiseAbs().maxCoeff() / 1e6,
                      (a.acceleration - b.acceleration).cwiseAbs().maxCoeff()});
    if (!same(a.displacement, b.displacement) || !same(a.velocity, b.velocity) ||
        !same(a.forces.memory, b.forces.memory) || !same(a.forces.total(), b.forces.total()) ||
        !same(a.acceleration, b.acceleration)) {
      ++mismatches;
    }
  }
  INFO("stopped at step " << stop << ", largest difference " << worst);
  CHECK(mismatches == 0);
  // The head's samples are those of the full run too.
  CHECK(same(head.samples.back().displacement, full.samples[static_cast<std::size_t>(stop)].displacement));
  return worst;
}

}  // namespace

TEST_CASE("checkpoint: a run stopped at a random step and resumed equals the uninterrupted run bit for bit",
          "[motion][checkpoint][heavy]") {
  std::mt19937 draw(20261213);
  std::uniform_int_distribution<int> step(1, 78);
  SECTION("level 1, regular head wave") {
    CHECK(interrupted_difference(small_setup(forces::Level::linear, false, 0.0), step(draw)) == 0.0);
    CHECK(interrupted_difference(small_setup(forces::Level::linear, false, 0.0), 32) == 0.0);  // a block boundary
  }
  SECTION("level 2, irregular sea (the phases come from the seed)") {
    CHECK(interrupted_difference(small_setup(forces::Level::froude_krylov, true, 0.0), step(draw) + 1) == 0.0);
  }
  SECTION("level 1 at forward speed (steady disturbance, m-terms, the speed history)") {
    CHECK(interrupted_difference(small_setup(forces::Level::linear, false, 3.0), step(draw) + 2) == 0.0);
  }
}

TEST_CASE("checkpoint: periodic checkpoints carry the step, and a state of another setup is refused", "[motion][checkpoint]") {
  const motion::SimulationSetup setup = small_setup(forces::Level::linear, false, 0.0);
  std::vector<int> steps;
  std::string state;
  motion::RunControl c;
  c.checkpoint_every = 25;
  c.on_checkpoint = [&](int step, double t, const std::string& s) {
    steps.push_back(step);
    CHECK(t == Approx(step * setup.dt));
    state = s;
  };
  (void)motion::simulate(setup, {}, c);
  CHECK(steps == std::vector<int>{25, 50, 75});  // not at the last step (80): the run is complete there

  motion::RunControl resume;
  resume.resume = &state;
  motion::SimulationSetup other = setup;
  other.dt = 0.2;
  other.duration = 16.0;  // 80 steps as well: the dt differs
  CHECK_THROWS_WITH(motion::simulate(other, {}, resume), Catch::Contains("dt"));
  motion::SimulationSetup other_wave = setup;
  waves::LinearWaveOptions wo;
  wo.heading = pi;
  other_wave.wave = std::make_shared<waves::AiryWave>(waves::AiryWave::from_length(0.6, 120.0, 0.0, wo));
  CHECK_THROWS_AS(motion::simulate(other_wave, {}, resume), CheckpointError);
  motion::SimulationSetup level2 = setup;
  level2.level = forces::Level::froude_krylov;
  CHECK_THROWS_WITH(motion::simulate(level2, {}, resume), Catch::Contains("level"));
  const std::string cut = state.substr(0, state.size() / 2);
  resume.resume = &cut;
  CHECK_THROWS_WITH(motion::simulate(setup, {}, resume), Catch::Contains("truncated"));
}

TEST_CASE("checkpoint: level 3 refuses checkpoints, naming the levels that support them", "[motion][checkpoint]") {
  motion::SimulationSetup s = small_setup(forces::Level::body_nonlinear, false, 0.0);
  s.duration = 1.0;
  motion::RunControl c;
  c.checkpoint_every = 2;
  CHECK_THROWS_WITH(motion::simulate(s, {}, c), Catch::Contains("levels 1 (linear) and 2 (froude_krylov)"));
}
