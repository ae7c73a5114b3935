// SPDX-License-Identifier: Apache-2.0
#pragma once
// The Wigley hull in head waves λ/L 1.2 through the whole simulation at two force levels, and their
// first harmonics in heave and pitch compared (tests/motion/test_level3.cpp, test_level4.cpp).
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>

#include <seakeep/geometry/hulls.hpp>
#include <seakeep/motion/simulation.hpp>

#include "../wigley_head_wave.hpp"

namespace seakeep::test {

struct Harmonic {
  double amplitude, phase;  ///< first harmonic a cos(ω t + phase) over the fitted window
};

/// Least-squares c + a cos ωt + b sin ωt over the samples with t ≥ from, of the displacement less
/// that of `calm` (the same run without the wave) when given.
inline Harmonic first_harmonic(const motion::SimulationResult& r, int dof, double omega, double from,
                        const motion::SimulationResult* calm = nullptr) {
  Eigen::MatrixXd a(0, 3);
  Eigen::VectorXd y(0);
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    const auto& s = r.samples[i];
    if (s.t < from - 1e-9) continue;
    a.conservativeResize(a.rows() + 1, 3);
    y.conservativeResize(y.size() + 1);
    a.row(a.rows() - 1) << 1.0, std::cos(omega * s.t), std::sin(omega * s.t);
    y[y.size() - 1] = s.displacement[dof] - (calm != nullptr ? calm->samples[i].displacement[dof] : 0.0);
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(y);
  return {std::hypot(c[1], c[2]), std::atan2(-c[2], c[1])};
}

inline double phase_difference_deg(double a, double b) {
  const double d = std::remainder(a - b, 2.0 * pi);
  return std::abs(d) * 180.0 / pi;
}

struct Run {
  motion::SimulationResult result;
  double seconds;
  double omega_e;
  double period_e;
};

struct RunSpec {
  double froude = 0.0;
  int panels_length = 16, panels_girth = 4;
  int steps_per_period = 32;
  int periods = 3;
  int fk_subdivision = 4;
  bool steady = true;  ///< the steady disturbance U n'_x at speed (level 1's steady_disturbance)
  bool convective = true;  ///< levels 3–4: the −V·∇φ of eq. (20) (SimulationSetup::convective_term)
};

/// The Wigley hull in head waves λ/L 1.2 of steepness ka (0: calm water, the same Δt), Δt = T_e/steps.
inline Run wigley_run(forces::Level level, double ka, const RunSpec& spec) {
  const auto hull = std::make_shared<geometry::WigleyHull>();
  const double length = 1.2 * 100.0;
  const double k = 2.0 * pi / length;
  const double omega = std::sqrt(default_gravity * k);
  const double speed = spec.froude * std::sqrt(default_gravity * 100.0);
  const double omega_e = omega + k * speed;  // head seas: ω_e = ω − k U cos μ, μ = π
  motion::SimulationSetup s;
  s.hull = hull;
  if (ka > 0.0) s.wave = test::wigley_head_wave(ka);
  s.level = level;
  s.speed = speed;
  s.steady_disturbance = spec.steady;
  s.convective_term = spec.convective;
  s.wetted_mesh = {spec.panels_length, spec.panels_girth};
  s.fk_mesh = {spec.panels_length, 2 * spec.panels_girth};
  s.fk_subdivision = spec.fk_subdivision;
  const double period_e = 2.0 * pi / omega_e;
  s.dt = period_e / spec.steps_per_period;
  s.duration = spec.periods * period_e;
  const auto start = std::chrono::steady_clock::now();
  Run run{motion::simulate(s), 0.0, omega_e, period_e};
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

/// Level 3 or 4 against level 1 in heave and pitch over the last encounter period; at speed the wave
/// response is the run less the calm-water run at the same speed (the steady flow's sinkage, trim
/// and start-up transient at ω ≈ g/(4U) are far larger than the response to a kA 0.001 wave and
/// differ between the levels: level 3 sinks and trims the meshed hull).
inline void compare_levels(const RunSpec& spec, bool assert_agreement,
                           forces::Level level = forces::Level::body_nonlinear) {
  const int n = static_cast<int>(level);
  const std::string name = "level " + std::to_string(n);
  const Run l1 = wigley_run(forces::Level::linear, 0.001, spec);
  const Run l2 = wigley_run(forces::Level::froude_krylov, 0.001, spec);
  const Run l3 = wigley_run(level, 0.001, spec);
  std::optional<Run> c1, c2, c3;
  if (spec.froude != 0.0 && spec.steady) {
    c1 = wigley_run(forces::Level::linear, 0.0, spec);
    c2 = wigley_run(forces::Level::froude_krylov, 0.0, spec);
    c3 = wigley_run(level, 0.0, spec);
  }
  const motion::SimulationResult* calm1 = c1 ? &c1->result : nullptr;
  const motion::SimulationResult* calm2 = c2 ? &c2->result : nullptr;
  const motion::SimulationResult* calm3 = c3 ? &c3->result : nullptr;
  const double from = (spec.periods - 1) * l1.period_e;  // the last encounter period
  const Harmonic h1 = first_harmonic(l1.result, 2, l1.omega_e, from, calm1);
  const Harmonic h3 = first_harmonic(l3.result, 2, l3.omega_e, from, calm3);
  const Harmonic p1 = first_harmonic(l1.result, 4, l1.omega_e, from, calm1);
  const Harmonic p3 = first_harmonic(l3.result, 4, l3.omega_e, from, calm3);
  // Level 2 shares level 3's Froude–Krylov and hydrostatics: level 3 against it isolates the
  // re-meshed hydrodynamics from the exact-versus-linear restoring and incident forces.
  const Harmonic h2 = first_harmonic(l2.result, 2, l2.omega_e, from, calm2);
  const Harmonic p2 = first_harmonic(l2.result, 4, l2.omega_e, from, calm2);
  const double dh = h3.amplitude / h1.amplitude - 1.0, dp = p3.amplitude / p1.amplitude - 1.0;
  const double fh = phase_difference_deg(h3.phase, h1.phase), fp = phase_difference_deg(p3.phase, p1.phase);
  const std::size_t steps = l3.result.samples.size() - 1;
  const forces::BodyNonlinearProfile& pr = l3.result.level3_profile;
  const auto per_step = [&](double seconds) { return 1e3 * seconds / static_cast<double>(steps + 1); };
  const auto mean_of = [&](const motion::SimulationResult& r, int dof) {
    double sum = 0.0;
    int count = 0;
    for (const auto& x : r.samples) {
      if (x.t < from - 1e-9) continue;
      sum += x.displacement[dof];
      ++count;
    }
    return sum / count;
  };
  WARN("Wigley λ/L 1.2 kA 0.001 Fn " << spec.froude << (spec.froude != 0.0 && !spec.steady ? " without the steady disturbance" : "") << ", " << l3.result.info.wetted_panels << " panels, " << steps
       << " steps of T_e/" << spec.steps_per_period << ", last encounter period"
       << (calm1 ? " (less the calm-water run)" : "") << ": heave level 1 " << h1.amplitude << " m, " << name << " "
       << h3.amplitude << " m (" << 100 * dh << " %), phase difference " << fh << "°; pitch level 1 "
       << p1.amplitude * 180 / pi << "°, " << name << " " << p3.amplitude * 180 / pi << "° (" << 100 * dp
       << " %), phase difference " << fp << "°; " << name << " against level 2: heave "
       << 100 * (h3.amplitude / h2.amplitude - 1.0) << " %, " << phase_difference_deg(h3.phase, h2.phase)
       << "°, pitch " << 100 * (p3.amplitude / p2.amplitude - 1.0) << " %, " << phase_difference_deg(p3.phase, p2.phase)
       << "°" << (calm1 ? "; calm-water mean heave level 1 " + std::to_string(mean_of(*calm1, 2)) + " m, " + name + " " +
                       std::to_string(mean_of(*calm3, 2)) + " m, mean pitch level 1 " +
                       std::to_string(mean_of(*calm1, 4) * 180 / pi) + "°, " + name + " " +
                       std::to_string(mean_of(*calm3, 4) * 180 / pi) + "°"
                 : std::string())
       << "\ncost per step [ms]: level 1 " << per_step(l1.seconds) << " (whole run); " << name << " " << per_step(l3.seconds)
       << " = meshing " << per_step(pr.meshing) << " + Rankine " << per_step(pr.rankine) << " + coefficients "
       << per_step(pr.coefficients) << " + solve " << per_step(pr.solve) << " + carry/BDF " << per_step(pr.carry)
       << " + forces (" << pr.evaluations << " evaluations) " << per_step(pr.forces) << "; ratio "
       << l3.seconds / l1.seconds << "; kernel evaluations " << pr.kernel_evaluations << ", points carried dry "
       << pr.dry_carried);
  if (assert_agreement) {
    CHECK(std::abs(dh) < 0.01);
    CHECK(std::abs(dp) < 0.01);
    CHECK(fh < 2.0);
    CHECK(fp < 2.0);
  }
  // Mesh bounds over the whole run (the counts, shapes and sizes the solver saw).
  const auto& meshes = l3.result.wetted_meshes;
  REQUIRE(meshes.size() == steps + 1);
  Index lo = meshes.front().panels, hi = lo;
  double aspect = 0.0, smallest = 1e300, largest = 0.0;
  for (const auto& m : meshes) {
    lo = std::min(lo, m.panels);
    hi = std::max(hi, m.panels);
    aspect = std::max(aspect, m.max_aspect_ratio);
    smallest = std::min(smallest, m.min_area);
    largest = std::max(largest, m.max_area);
  }
  INFO("panels " << lo << "–" << hi << ", aspect ≤ " << aspect << ", areas " << smallest << "–" << largest << " m²");
  CHECK(hi - lo <= 8);
  CHECK(aspect < 6.0);
  CHECK(smallest > 0.1 * largest);
}


}  // namespace seakeep::test
