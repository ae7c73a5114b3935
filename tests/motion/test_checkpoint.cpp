// SPDX-License-Identifier: Apache-2.0
// Checkpoint and restart through motion::simulate (RunControl): a run stopped at a step drawn at
// random, then resumed from its checkpoint, gives every sample after the stop bit for bit as the
// uninterrupted run, at levels 1 and 2, in a regular and an irregular sea, at zero and forward
// speed, and at levels 3 and 4 (re-panelised hull, past surfaces, φ carried to body-fixed points);
// a state of another setup or level is refused.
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
  // Levels 3–4: the wetted-mesh records of every accepted step, the resumed run's included.
  CHECK(tail.wetted_meshes.size() == full.wetted_meshes.size());
  for (std::size_t k = 0; k < std::min(tail.wetted_meshes.size(), full.wetted_meshes.size()); ++k) {
    const forces::WettedMeshRecord& a = tail.wetted_meshes[k];
    const forces::WettedMeshRecord& b = full.wetted_meshes[k];
    if (a.t != b.t || a.panels != b.panels || a.volume != b.volume || a.min_area != b.min_area ||
        a.mapping_max_turn_deg != b.mapping_max_turn_deg || a.elevation_max != b.elevation_max) {
      ++mismatches;
    }
  }
  CHECK(tail.level3_profile.accepts == full.level3_profile.accepts);
  CHECK(tail.level3_profile.kernel_evaluations == full.level3_profile.kernel_evaluations);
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

/// Levels 3–4 on a coarser mesh (6 × 2 panels a side): 20 steps of 0.25 s in the head wave (the
/// motions grow from rest, so the re-panelised meshes differ from step to step).
motion::SimulationSetup level3_setup(forces::Level level, double speed) {
  motion::SimulationSetup s = small_setup(level, false, speed);
  s.wetted_mesh = {6, 2};
  s.fk_mesh = {6, 4};
  s.duration = 5.0;
  return s;
}

TEST_CASE("checkpoint: a level-3 or level-4 run stopped at a random step and resumed equals the uninterrupted run bit for bit",
          "[motion][checkpoint][level3][heavy]") {
  std::mt19937 draw(20261214);
  std::uniform_int_distribution<int> step(2, 18);
  SECTION("level 3 (body nonlinear)") {
    const motion::SimulationSetup s = level3_setup(forces::Level::body_nonlinear, 0.0);
    CHECK(interrupted_difference(s, step(draw)) == 0.0);
    CHECK(interrupted_difference(s, 1) == 0.0);  // one earlier step in the backward difference
  }
  SECTION("level 4 (body exact)") {
    CHECK(interrupted_difference(level3_setup(forces::Level::body_exact, 0.0), step(draw)) == 0.0);
  }
  SECTION("level 3 at forward speed (waterline segments of the past surfaces)") {
    CHECK(interrupted_difference(level3_setup(forces::Level::body_nonlinear, 3.0), step(draw)) == 0.0);
  }
}

TEST_CASE("checkpoint: a level-3 state is refused at another level and another level's at level 3", "[motion][checkpoint][level3]") {
  const motion::SimulationSetup s3 = level3_setup(forces::Level::body_nonlinear, 0.0);
  std::string state3;
  motion::RunControl c;
  c.checkpoint_every = 10;
  c.on_checkpoint = [&](int, double, const std::string& s) { state3 = s; };
  (void)motion::simulate(s3, {}, c);
  REQUIRE_FALSE(state3.empty());

  motion::RunControl resume;
  resume.resume = &state3;
  for (const auto other : {forces::Level::body_exact, forces::Level::linear}) {
    INFO("resumed at level " << static_cast<int>(other));
    motion::SimulationSetup s = s3;
    s.level = other;
    CHECK_THROWS_AS(motion::simulate(s, {}, resume), CheckpointError);
    CHECK_THROWS_WITH(motion::simulate(s, {}, resume), Catch::Contains("level"));
  }
  // A level-1 state at level 3.
  motion::SimulationSetup s1 = s3;
  s1.level = forces::Level::linear;
  std::string state1;
  c.on_checkpoint = [&](int, double, const std::string& s) { state1 = s; };
  (void)motion::simulate(s1, {}, c);
  resume.resume = &state1;
  CHECK_THROWS_WITH(motion::simulate(s3, {}, resume), Catch::Contains("level"));
  // Another run length: the level-3 solver's history is sized for the run.
  motion::SimulationSetup longer = s3;
  longer.duration = 6.0;
  resume.resume = &state3;
  CHECK_THROWS_AS(motion::simulate(longer, {}, resume), CheckpointError);
  // A truncated level-3 state.
  const std::string cut = state3.substr(0, state3.size() - 100);
  resume.resume = &cut;
  CHECK_THROWS_WITH(motion::simulate(s3, {}, resume), Catch::Contains("truncated"));
}
