// SPDX-License-Identifier: Apache-2.0
// Two independent paths through the solver: forced harmonic heave of the hemisphere stepped in time
// to a steady state, against the coefficients from the impulse response.
#include <catch2/catch.hpp>

#include <cmath>

#include <seakeep/bem/radiation.hpp>
#include <seakeep/bem/transient_solver.hpp>
#include <seakeep/core/constants.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>

using namespace seakeep;

namespace {
struct PathResult { double a_forced, b_forced, a_irf, b_irf; };
PathResult two_paths(int n_azimuth, double dt_nd, double ramp_periods, double total_periods, bool lid = false);
}  // namespace

TEST_CASE("Forced heave at steady state gives the impulse-response A33 and B33", "[bem][radiation][heavy]") {
  // ka = 0.8, 64 panels, Δt √(g/a) = 0.2, ramp 2 periods, record 8 periods (fit the last 3).
  // Measured: the forced path is stable to 0.1 % in Δt (0.2 → 0.05) and in record length (8 → 32
  // periods); the impulse-response path is not: its K(t) carries the interior (irregular-frequency)
  // mode of the source formulation, an oscillation at ka ≈ 2.68 on this mesh that does not decay and
  // grows slowly (amplitude 0.05 → 0.12 K(0) between t √(g/a) = 60 and 200), so its transforms move
  // with the record length (A33 0.478, 0.492, 0.465 for 8, 16, 32 periods). This is the body-only
  // formulation (the default): measured agreement 2.0 % in A33, 0.6 % in B33. With the interior lid
  // the 1 % holds (next test).
  const PathResult r = two_paths(8, 0.2, 2.0, 8.0);
  INFO("forced: A33 " << r.a_forced << " B33 " << r.b_forced << "; impulse response: A33 " << r.a_irf << " B33 " << r.b_irf);
  CHECK(r.a_forced == Approx(r.a_irf).epsilon(0.025));
  CHECK(r.b_forced == Approx(r.b_irf).epsilon(0.025));
  // And the forced path against Hulme (1982) at ka = 0.8: A33 0.4698, B33 0.2899 (4 % of the peaks;
  // 64 panels: the first-order panel error dominates).
  CHECK(std::abs(r.a_forced - 0.4698) < 0.04 * 0.876);
  CHECK(std::abs(r.b_forced - 0.2899) < 0.04 * 0.341);
}

TEST_CASE("With the interior lid the two paths agree within 1 %", "[bem][radiation][irregular][heavy]") {
  // The same run with the lid (rankine_system.hpp): the impulse response no longer carries the
  // growing interior mode, so its transforms no longer move with the record length (A33 at ka 0.8:
  // 0.4905, 0.4903 for 8 and 16 periods, against 0.478, 0.492 without the lid). Measured: forced
  // A33 0.4918, B33 0.3031; impulse response 0.4905, 0.3047 (0.27 %, 0.54 %).
  const PathResult r = two_paths(8, 0.2, 2.0, 8.0, true);
  INFO("lid, forced: A33 " << r.a_forced << " B33 " << r.b_forced << "; impulse response: A33 " << r.a_irf << " B33 " << r.b_irf);
  CHECK(r.a_forced == Approx(r.a_irf).epsilon(0.01));
  CHECK(r.b_forced == Approx(r.b_irf).epsilon(0.01));
}

namespace {
PathResult two_paths(int n_azimuth, double dt_nd, double ramp_periods, double total_periods, bool lid) {
  const double a = 1.0;
  const double g = 9.81;
  const double rho = 1025.0;
  const auto mesh = geometry::panelise_wetted(geometry::Hemisphere(a), {n_azimuth, n_azimuth / 2});
  const double tau = std::sqrt(a / g);
  const double dt = dt_nd * tau;
  const double ka = 0.8;
  const double omega = std::sqrt(ka * g / a);
  const double period = 2.0 * pi / omega;
  // Ramp over two periods, then eight periods; fit the last three.
  const int steps = static_cast<int>(std::ceil(total_periods * period / dt));
  bem::HistoryOptions history;
  history.dt = dt;
  history.steps = steps;
  history.g = g;
  history.lid.enabled = lid;
  bem::TransientSolver solver(mesh, history);
  const Index n = solver.panels().size();
  const Eigen::VectorXd n3 = solver.panels().normals.col(2);
  const Eigen::VectorXd w3 = (n3.array() * solver.panels().areas.array()).matrix();
  const Eigen::VectorXd phi_inf = solver.impulsive_potential(n3);  // φ∞ per unit heave velocity
  auto ramp = [&](double t) { return t >= ramp_periods * period ? 1.0 : 0.5 * (1 - std::cos(pi * t / (ramp_periods * period))); };
  auto dramp = [&](double t) { return t >= ramp_periods * period ? 0.0 : 0.5 * pi / (ramp_periods * period) * std::sin(pi * t / (ramp_periods * period)); };
  auto d2ramp = [&](double t) { return t >= ramp_periods * period ? 0.0 : 0.5 * std::pow(pi / (ramp_periods * period), 2) * std::cos(pi * t / (ramp_periods * period)); };
  // ξ = r(t) sin ωt: velocity and acceleration analytically.
  auto velocity = [&](double t) { return dramp(t) * std::sin(omega * t) + ramp(t) * omega * std::cos(omega * t); };
  auto acceleration = [&](double t) {
    return d2ramp(t) * std::sin(omega * t) + 2 * dramp(t) * omega * std::cos(omega * t) - ramp(t) * omega * omega * std::sin(omega * t);
  };
  std::vector<double> memory_force(static_cast<std::size_t>(steps) + 1);
  for (int M = 0; M <= steps; ++M) {
    const double t = M * dt;
    const bem::StepPotential phi = solver.step(velocity(t) * n3);
    memory_force[static_cast<std::size_t>(M)] = phi.memory.dot(w3);
    (void)n;
  }
  // F3 = ρ Σ ∂φ/∂t n3 a: the impulsive part exactly (A∞ ξ̈), the memory part by central differences.
  const double a_inf = -rho * phi_inf.dot(w3);
  Eigen::MatrixXd design(0, 2);
  std::vector<double> rows_t;
  std::vector<double> rows_f;
  for (int M = 1; M < steps; ++M) {
    const double t = M * dt;
    if (t < (total_periods - 3.0) * period) continue;
    const double dmem = (memory_force[static_cast<std::size_t>(M + 1)] - memory_force[static_cast<std::size_t>(M - 1)]) / (2 * dt);
    const double force = rho * (-a_inf / rho * acceleration(t) + dmem);
    rows_t.push_back(t);
    rows_f.push_back(force);
  }
  // Steady state F = −A ξ̈ − B ξ̇ with ξ = sin ωt: F = A ω² sin ωt − B ω cos ωt.
  Eigen::MatrixXd X(static_cast<Index>(rows_t.size()), 2);
  Eigen::VectorXd y(static_cast<Index>(rows_t.size()));
  for (std::size_t i = 0; i < rows_t.size(); ++i) {
    X(static_cast<Index>(i), 0) = omega * omega * std::sin(omega * rows_t[i]);
    X(static_cast<Index>(i), 1) = -omega * std::cos(omega * rows_t[i]);
    y[static_cast<Index>(i)] = rows_f[i];
  }
  const Eigen::Vector2d ab = X.colPivHouseholderQr().solve(y);
  // The same mesh and time step through the impulse response.
  bem::RadiationOptions opt;
  opt.dt = dt;
  opt.duration = total_periods * period;
  opt.modes = {false, false, true, false, false, false};
  opt.lid.enabled = lid;
  const auto fc = bem::frequency_coefficients(bem::radiation_irf(mesh, opt), {omega});
  const double mass = rho * 2.0 / 3.0 * pi * a * a * a;
  return {ab[0] / mass, ab[1] / (mass * omega), fc.added_mass[0](2, 2) / mass, fc.damping[0](2, 2) / (mass * omega)};
}
}  // namespace

