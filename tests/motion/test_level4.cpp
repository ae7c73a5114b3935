// SPDX-License-Identifier: Apache-2.0
// Level 4, body exact, through the whole simulation (Singh & Sen 2007 §2(c), Fig. 4; METHOD.md §6;
// issue 6): the hull meshed below the incident surface η_I and mapped to z = 0. For η_I = const the
// run is level 3's for the hull shifted by that constant; at vanishing steepness it agrees with
// level 1 in heave and pitch amplitude and phase (Wigley, λ/L 1.2, head seas, Fn 0).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <seakeep/core/error.hpp>
#include <seakeep/forces/body_nonlinear_force_model.hpp>
#include <seakeep/geometry/hydrostatics.hpp>

#include "level_comparison.hpp"

using namespace seakeep;

namespace {

/// Still water standing at z = c: η_I = c, no motion, p = ρ g (c − z) below it.
class RaisedStillWater final : public waves::IncidentWave {
 public:
  explicit RaisedStillWater(double level) : level_(level) {}
  [[nodiscard]] double elevation(double, double, double) const noexcept override { return level_; }
  [[nodiscard]] waves::WaveState evaluate(const Vec3& x, double) const noexcept override {
    waves::WaveState s;
    s.elevation = level_;
    s.wet = x.z() <= level_;
    s.total_pressure = s.wet ? rho_ * g_ * (level_ - x.z()) : 0.0;
    s.dynamic_pressure = s.total_pressure + rho_ * g_ * x.z();
    s.dphi_dt = s.wet ? -g_ * level_ : 0.0;
    return s;
  }
  [[nodiscard]] double gravity() const noexcept override { return g_; }
  [[nodiscard]] double density() const noexcept override { return rho_; }
  [[nodiscard]] double depth() const noexcept override { return INFINITY; }
  [[nodiscard]] double heading() const noexcept override { return 0.0; }

 private:
  double level_;
  double g_ = default_gravity;
  double rho_ = default_sea_water_density;
};

motion::SimulationSetup decay_setup(forces::Level level, double heave0) {
  motion::SimulationSetup s;
  s.hull = std::make_shared<geometry::WigleyHull>();
  s.level = level;
  s.wetted_mesh = {8, 3};
  s.fk_mesh = {12, 6};
  s.fk_subdivision = 2;
  s.dt = 0.35;
  s.duration = 7.0;
  s.free_dofs = {false, false, true, false, false, false};
  s.initial_displacement[2] = heave0;
  return s;
}

double largest(const Vec6& a) { return a.cwiseAbs().maxCoeff(); }

}  // namespace

TEST_CASE("Level 4 with a constant incident elevation is level 3 for the hull shifted by it", "[motion][level4][heavy]") {
  // The water stands at z = c: level 4 meshes the hull below z = c and maps it down by c, which is
  // the level-3 mesh of the hull lowered by c; its Froude–Krylov and hydrostatics, ρ g (c − z) over
  // the hull, are level 3's ρ g (−z) over the lowered hull. A heave decay from c + 0.3 m at level 4
  // must then be level 3's from 0.3 m, raised by c, at every step. (Heave only: with pitch free the
  // two differ by 2e-6 rad through the level-2 Froude–Krylov quadrature, whose one-point moment of
  // the uniform ρ g c over a non-planar fine quadrilateral is not exact; that is not the solver, and
  // the prescribed-motion case below compares the hydrodynamics in all modes.)
  const double c = 0.6;
  motion::SimulationSetup s4 = decay_setup(forces::Level::body_exact, c + 0.3);
  s4.wave = std::make_shared<RaisedStillWater>(c);
  const motion::SimulationResult r4 = motion::simulate(s4);
  const motion::SimulationResult r3 = motion::simulate(decay_setup(forces::Level::body_nonlinear, 0.3));
  REQUIRE(r4.samples.size() == r3.samples.size());
  double d_heave = 0.0, heave_range = 0.0;
  for (std::size_t i = 0; i < r3.samples.size(); ++i) {
    d_heave = std::max(d_heave, std::abs(r4.samples[i].displacement[2] - c - r3.samples[i].displacement[2]));
    heave_range = std::max(heave_range, std::abs(r3.samples[i].displacement[2]));
  }
  INFO(r3.samples.size() << " samples: largest heave difference " << d_heave << " m (of " << heave_range
                         << " m); level-4 panels " << r4.wetted_meshes.back().panels << ", level 3 "
                         << r3.wetted_meshes.back().panels);
  CHECK(d_heave < 1e-10);
  CHECK(std::abs(r3.samples.back().displacement[2]) < 0.5 * 0.3);  // it did move: a decay, not rest
  // The mapping of a constant shift turns no panel and keeps every area.
  for (const auto& m : r4.wetted_meshes) {
    CHECK(m.mapping_max_turn_deg < 1e-4);
    CHECK(m.mapping_min_area_ratio == Approx(1.0).epsilon(1e-9));
    CHECK(m.elevation_min == c);
    CHECK(m.elevation_max == c);
  }
}

TEST_CASE("Level 4 with a constant incident elevation: the hydrodynamics of a prescribed heave and pitch are level 3's",
          "[motion][level4]") {
  // The force models on one prescribed motion (heave and pitch at 0.5 rad/s), level 4 raised by c:
  // A∞, the memory force (BDF of φ carried over re-meshed steps), the rotation-of-normal terms and
  // the panel φ must be level 3's to rounding.
  const double c = 0.6, dt = 0.35, w = 0.5;
  const int steps = 14;
  const auto hull = std::make_shared<geometry::WigleyHull>();
  forces::PotentialModelOptions o;
  o.hull = hull;
  o.wetted_mesh = {8, 3};
  o.fk_mesh = {12, 6};
  o.fk_subdivision = 2;
  o.dt = dt;
  o.steps = steps + 1;
  o.mass = forces::default_mass_properties(hull->particulars(),
                                           geometry::compute_hydrostatics(geometry::panelise_wetted(*hull, {8, 3})), o.rho);
  forces::BodyNonlinearModelOptions o3;
  o3.common = o;
  forces::BodyNonlinearModelOptions o4 = o3;
  o4.body_exact = true;
  o4.common.wave = std::make_shared<RaisedStillWater>(c);
  forces::BodyNonlinearForceModel level3(o3), level4(o4);
  double d_added = 0.0, d_memory = 0.0, d_rotation = 0.0, d_phi = 0.0, d_force = 0.0, d_moment = 0.0;
  double s_added = 0.0, s_memory = 0.0, s_rotation = 0.0, s_phi = 0.0, s_force = 0.0, s_moment = 0.0;
  for (int m = 0; m <= steps; ++m) {
    forces::BodyState s;
    s.t = m * dt;
    s.displacement[2] = 0.4 * std::sin(w * s.t);
    s.displacement[4] = 0.015 * std::sin(w * s.t + 0.7);
    s.velocity[2] = 0.4 * w * std::cos(w * s.t);
    s.velocity[4] = 0.015 * w * std::cos(w * s.t + 0.7);
    forces::BodyState raised = s;
    raised.displacement[2] += c;
    level3.accept(s);
    level4.accept(raised);
    d_added = std::max(d_added, (level4.impulsive_added_mass() - level3.impulsive_added_mass()).cwiseAbs().maxCoeff());
    s_added = std::max(s_added, level3.impulsive_added_mass().cwiseAbs().maxCoeff());
    d_phi = std::max(d_phi, (level4.panel_potential()->potential - level3.panel_potential()->potential).cwiseAbs().maxCoeff());
    s_phi = std::max(s_phi, level3.panel_potential()->potential.cwiseAbs().maxCoeff());
    const forces::ForceBreakdown a = level3.evaluate(s), b = level4.evaluate(raised);
    d_memory = std::max(d_memory, largest(b.memory - a.memory));
    s_memory = std::max(s_memory, largest(a.memory));
    d_rotation = std::max(d_rotation, largest(b.forward_speed - a.forward_speed));
    s_rotation = std::max(s_rotation, largest(a.forward_speed));
    const Vec6 exact_a = a.froude_krylov + a.hydrostatic, exact_b = b.froude_krylov + b.hydrostatic;
    d_force = std::max(d_force, (exact_b - exact_a).head<3>().cwiseAbs().maxCoeff());
    s_force = std::max(s_force, exact_a.head<3>().cwiseAbs().maxCoeff());
    d_moment = std::max(d_moment, (exact_b - exact_a).tail<3>().cwiseAbs().maxCoeff());
    s_moment = std::max(s_moment, exact_a.tail<3>().cwiseAbs().maxCoeff());
  }
  INFO("relative differences: A∞ " << d_added / s_added << ", memory " << d_memory / s_memory << " (of " << s_memory
                                   << "), rotation terms " << d_rotation / s_rotation << ", panel φ " << d_phi / s_phi
                                   << "; Froude–Krylov + hydrostatic force " << d_force / s_force << " (of " << s_force
                                   << " N), moment " << d_moment / s_moment << " (of " << s_moment << " N m)");
  CHECK(s_memory > 0.0);
  CHECK(d_added <= 1e-10 * s_added);
  // The memory sums run through the exact transient kernel, whose own accuracy (≈1e-10) sets these.
  CHECK(d_memory <= 1e-8 * s_memory);
  CHECK(d_rotation <= 1e-9 * s_rotation);
  CHECK(d_phi <= 1e-8 * s_phi);
  // Froude–Krylov + hydrostatics: the forces to rounding; the moments differ by the one-point
  // quadrature of the uniform ρ g c over non-planar fine quadrilaterals (the level-2 code).
  CHECK(d_force <= 1e-10 * s_force);
  CHECK(d_moment <= 1e-3 * s_moment);
}

TEST_CASE("Level 4 agrees with level 1 at kA = 0.001 (Wigley, λ/L 1.2, head seas, Fn 0, 128 panels, T/24)",
          "[motion][level4][heavy]") {
  test::RunSpec spec;
  spec.steps_per_period = 24;
  spec.fk_subdivision = 2;
  test::compare_levels(spec, true, forces::Level::body_exact);
}

TEST_CASE("Level 4 agrees with level 1 at kA = 0.001 and Fn 0.2 without the steady disturbance (m-terms kept)",
          "[.][motion][level4]") {
  // Level 3's hidden Fn 0.2 comparison at level 4 (128 panels, T_e/32; about a minute on 2 cores).
  test::RunSpec spec;
  spec.froude = 0.2;
  spec.steady = false;
  test::compare_levels(spec, true, forces::Level::body_exact);
}
