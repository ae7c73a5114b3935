// SPDX-License-Identifier: Apache-2.0
// Bad input to the simulation is refused before any work, with a message naming the value.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include <seakeep/core/error.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/motion/simulation.hpp>
#include <seakeep/waves/airy.hpp>

using namespace seakeep;

namespace {
motion::SimulationSetup hemisphere_setup() {
  motion::SimulationSetup s;
  s.hull = std::make_shared<geometry::Hemisphere>(1.0);
  s.wetted_mesh = {8, 4};
  s.dt = 0.05;
  s.duration = 0.5;
  s.free_dofs = {false, false, true, false, false, false};
  return s;
}
}  // namespace

TEST_CASE("Simulation input errors name the value", "[motion][errors]") {
  auto s = hemisphere_setup();
  s.dt = 0.0;
  CHECK_THROWS_AS(motion::check_setup(s), ParameterError);
  CHECK_THROWS_WITH(motion::check_setup(s), Catch::Contains("dt = 0 s must be positive"));
  s.dt = -0.1;
  CHECK_THROWS_WITH(motion::check_setup(s), Catch::Contains("dt = -0.1 s"));

  // Forward Euler: ω_max Δt ≤ 0.1 (heave ω_n ≈ 3.3 rad/s for a = 1 m).
  s = hemisphere_setup();
  s.integrator = motion::IntegratorKind::forward_euler;
  s.dt = 0.1;
  CHECK_THROWS_AS(motion::check_setup(s), ParameterError);
  CHECK_THROWS_WITH(motion::check_setup(s), Catch::Contains("dt = 0.1 s is beyond the stability bound of forward_euler"));
  s.dt = 0.02;
  const auto info = motion::check_setup(s);
  CHECK(info.dt_limit > 0.02);
  CHECK(info.omega_max * 0.02 < 0.1);
  // RK4 accepts the larger step.
  s.integrator = motion::IntegratorKind::rk4;
  s.dt = 0.1;
  CHECK_NOTHROW(motion::check_setup(s));

  s = hemisphere_setup();
  s.speed = std::nan("");
  CHECK_THROWS_WITH(motion::check_setup(s), Catch::Contains("forward speed nan m/s must be finite"));
  s = hemisphere_setup();
  s.level = static_cast<forces::Level>(5);
  CHECK_THROWS_WITH(motion::check_setup(s), Catch::Contains("level 5 is not valid"));
  s = hemisphere_setup();
  s.level = forces::Level::body_exact;
  CHECK_NOTHROW(motion::check_setup(s));
  s = hemisphere_setup();
  s.free_dofs = {};
  CHECK_THROWS_WITH(motion::check_setup(s), Catch::Contains("no free degree of freedom"));
}

TEST_CASE("A wave that leaves the bow or stern dry is refused at level 1", "[motion][errors]") {
  auto s = hemisphere_setup();
  waves::LinearWaveOptions wo;
  wo.heading = pi;
  // Trough 1.2 m below the waterline: deeper than the hemisphere's keel near its ends.
  s.wave = std::make_shared<waves::AiryWave>(waves::AiryWave::from_length(1.2, 20.0, 0.0, wo));
  s.duration = 4.0;
  CHECK_THROWS_AS(motion::check_setup(s), ParameterError);
  CHECK_THROWS_WITH(motion::check_setup(s), Catch::Contains("leaves the") && Catch::Contains("dry"));
  // Level 2 integrates over the exact wetted hull and takes it.
  s.level = forces::Level::froude_krylov;
  s.fk_mesh = {8, 6};
  CHECK_NOTHROW(motion::check_setup(s));
  // A trough at one end only (half a wave length = the diameter: the crest is at the other end)
  // is a notice, not a refusal.
  s = hemisphere_setup();
  s.wave = std::make_shared<waves::AiryWave>(waves::AiryWave::from_length(0.6, 4.0, 0.0, wo));
  int notices = 0;
  s.notice = [&](std::string_view m) {
    ++notices;
    CHECK_THAT(std::string(m), Catch::Contains("uncovers the keel at one end"));
  };
  CHECK_NOTHROW(motion::check_setup(s));
  CHECK(notices == 1);
}

namespace {
/// An incident wave that turns to NaN after t_bad, for the watchdog test.
class PoisonedWave final : public waves::IncidentWave {
 public:
  explicit PoisonedWave(double t_bad) : airy_(0.01, 3.0), t_bad_(t_bad) {}
  double elevation(double x, double y, double t) const noexcept override { return airy_.elevation(x, y, t); }
  waves::WaveState evaluate(const Vec3& x, double t) const noexcept override {
    waves::WaveState w = airy_.evaluate(x, t);
    if (t > t_bad_) w.dynamic_pressure = std::nan("");
    return w;
  }
  double gravity() const noexcept override { return airy_.gravity(); }
  double density() const noexcept override { return airy_.density(); }
  double depth() const noexcept override { return airy_.depth(); }
  double heading() const noexcept override { return airy_.heading(); }

 private:
  waves::AiryWave airy_;
  double t_bad_;
};
}  // namespace

TEST_CASE("The watchdog stops a run with the time, step and degree of freedom", "[motion][errors]") {
  // A motion beyond its bound: heave released 0.2 m high with a 0.1 m bound.
  auto s = hemisphere_setup();
  s.initial_displacement[2] = 0.09;
  s.initial_velocity[2] = 1.0;
  s.watchdog_translation = 0.1;
  int samples = 0;
  try {
    motion::simulate(s, [&](const motion::TimeSample&) { ++samples; });
    FAIL("the watchdog did not stop the run");
  } catch (const DivergenceError& e) {
    INFO(e.what());
    CHECK_THAT(std::string(e.what()), Catch::Contains("heave = ") && Catch::Contains("beyond the watchdog bound 0.1 m"));
    CHECK(e.step() >= 1);
    CHECK(e.step() == samples);  // every step before the stop was delivered
    CHECK(e.time() == Approx(e.step() * s.dt));
  }
  // Non-finite forces: a wave whose pressure turns to NaN after 0.2 s.
  s = hemisphere_setup();
  s.wave = std::make_shared<PoisonedWave>(0.2);
  try {
    motion::simulate(s);
    FAIL("the watchdog did not stop the run");
  } catch (const DivergenceError& e) {
    INFO(e.what());
    CHECK_THAT(std::string(e.what()), Catch::Contains("no longer finite"));
    CHECK(e.time() > 0.2 - 1e-9);
    CHECK(e.time() < 0.2 + 2 * s.dt);
  }
}

TEST_CASE("Level 1 carries on through a bow emergence, with one notice, or stops on request", "[motion][errors]") {
  // A 1 m hemisphere released 0.5 m above its equilibrium in a small wave: its rim (the 'bow' and
  // 'stern' points of the level-1 check, keel depth 0.44 m within 5 % of the length of the ends)
  // leaves the water in the first half period.
  auto s = hemisphere_setup();
  s.wave = std::make_shared<waves::AiryWave>(0.01, 3.0);
  s.initial_displacement[2] = 0.5;
  s.duration = 0.3;
  int notices = 0;
  std::string first;
  s.notice = [&](std::string_view m) {
    ++notices;
    first = std::string(m);
  };
  const auto result = motion::simulate(s);
  CHECK(result.emerged_samples > 1);
  CHECK(notices == 1);
  CHECK_THAT(first, Catch::Contains("is out of the water"));
  s.stop_on_emergence = true;
  CHECK_THROWS_AS(motion::simulate(s), ParameterError);
}
