// SPDX-License-Identifier: Apache-2.0
// Levels 1 and 2 through the whole simulation: they agree at vanishing steepness and differ at
// kA = 0.08 (Wigley, λ/L = 1.2, head seas, Fn 0; METHOD.md §6, §9).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <seakeep/geometry/hulls.hpp>
#include <seakeep/motion/simulation.hpp>

#include "../wigley_head_wave.hpp"

using namespace seakeep;

namespace {

motion::SimulationResult wigley_run(forces::Level level, double ka) {
  const auto hull = std::make_shared<geometry::WigleyHull>();
  const double length = 1.2 * 100.0;
  const double k = 2.0 * pi / length;
  motion::SimulationSetup s;
  s.hull = hull;
  s.wave = test::wigley_head_wave(ka);
  const double period = 2.0 * pi / std::sqrt(default_gravity * k);
  s.level = level;
  s.wetted_mesh = {16, 4};
  s.fk_mesh = {16, 8};
  s.fk_subdivision = 4;
  s.dt = period / 32.0;
  s.duration = 3.0 * period;
  return motion::simulate(s);
}

/// Largest difference over the last wave period relative to level 1's largest |value| there.
double difference(const motion::SimulationResult& a, const motion::SimulationResult& b, int dof) {
  const std::size_t n = a.samples.size();
  const std::size_t from = n - 33;  // the last wave period
  double diff = 0.0, scale = 0.0;
  for (std::size_t i = from; i < n; ++i) {
    diff = std::max(diff, std::abs(a.samples[i].displacement[dof] - b.samples[i].displacement[dof]));
    scale = std::max(scale, std::abs(a.samples[i].displacement[dof]));
  }
  return diff / scale;
}

}  // namespace

TEST_CASE("Levels 1 and 2 agree at kA = 0.001 and differ at kA = 0.08 (Wigley, λ/L 1.2, Fn 0)", "[forces][levels][heavy]") {
  const auto l1_small = wigley_run(forces::Level::linear, 0.001);
  const auto l2_small = wigley_run(forces::Level::froude_krylov, 0.001);
  const double heave_small = difference(l1_small, l2_small, 2);
  const double pitch_small = difference(l1_small, l2_small, 4);
  INFO("kA 0.001: heave differs by " << 100 * heave_small << " %, pitch by " << 100 * pitch_small << " %");
  CHECK(heave_small < 0.01);
  CHECK(pitch_small < 0.01);
  const auto l1_steep = wigley_run(forces::Level::linear, 0.08);
  const auto l2_steep = wigley_run(forces::Level::froude_krylov, 0.08);
  const double heave_steep = difference(l1_steep, l2_steep, 2);
  const double pitch_steep = difference(l1_steep, l2_steep, 4);
  INFO("kA 0.08: heave differs by " << 100 * heave_steep << " %, pitch by " << 100 * pitch_steep << " %");
  CHECK(heave_steep > 2.0 * heave_small);
  WARN("Wigley λ/L 1.2 Fn 0, level 2 vs level 1 over the third wave period: kA 0.001 heave "
       << 100 * heave_small << " %, pitch " << 100 * pitch_small << " %; kA 0.08 heave " << 100 * heave_steep
       << " %, pitch " << 100 * pitch_steep << " %");
}
